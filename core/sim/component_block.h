#pragma once

#include "sim/page_aligned_allocator.h"

#include <algorithm>
#include <cstddef>
#include <span>
#include <utility>

namespace ks::sim {

/// K float arrays of one length in ONE allocation, component c at c * stride() floats from data():
/// structure of arrays for the step loops, and one block a caller can view as an N x K array with
/// strides (sizeof(float), stride() * sizeof(float)) — the Python module's positions, velocities
/// and colours are such views (core/python/py_simulation.cpp).
///
/// The stride is the capacity, rounded so that every component starts on a cache line, and on a
/// page once the block is page aligned (page_aligned_allocator.h: the components then have the same
/// offset modulo 4096, as separately allocated arrays had). Growing moves every component to its
/// place in the new block, so the layout rule holds at any size. Like std::vector: new entries are
/// zero, resize grows geometrically, a copy holds only the entries (its capacity is its size,
/// rounded), equality compares the entries.
template <std::size_t K>
class ComponentBlock
{
public:
    static constexpr std::size_t kComponents = K;

    ComponentBlock() = default;
    ComponentBlock(const ComponentBlock& other) { assign(other); }
    ComponentBlock(ComponentBlock&& other) noexcept { swap(other); }
    ComponentBlock& operator=(const ComponentBlock& other)
    {
        if (this != &other)
            assign(other);
        return *this;
    }
    ComponentBlock& operator=(ComponentBlock&& other) noexcept
    {
        ComponentBlock moved(std::move(other));
        swap(moved);
        return *this;
    }
    ~ComponentBlock() = default;

    /// Entries per component.
    std::size_t size() const { return m_size; }
    bool empty() const { return m_size == 0; }
    /// Entries per component before the block must move.
    std::size_t capacity() const { return m_stride; }
    /// Floats from one component's first entry to the next component's.
    std::size_t stride() const { return m_stride; }

    /// Component c's entries.
    std::span<float> operator[](std::size_t c) { return {m_data.data() + c * m_stride, m_size}; }
    std::span<const float> operator[](std::size_t c) const { return {m_data.data() + c * m_stride, m_size}; }

    /// The block: component c, entry i is data()[c * stride() + i].
    float* data() { return m_data.data(); }
    const float* data() const { return m_data.data(); }

    /// Every component to n entries (new entries are zero).
    void resize(std::size_t n)
    {
        if (n > m_stride)
            moveTo(roundedStride(std::max(n, 2 * m_stride)));
        if (n > m_size)
            for (std::size_t c = 0; c < K; ++c)
                std::fill(m_data.data() + c * m_stride + m_size, m_data.data() + c * m_stride + n, 0.0f);
        m_size = n;
    }
    /// Room for n entries per component.
    void reserve(std::size_t n)
    {
        if (n > m_stride)
            moveTo(roundedStride(n));
    }
    void clear() { m_size = 0; }

    bool operator==(const ComponentBlock& other) const
    {
        if (m_size != other.m_size)
            return false;
        for (std::size_t c = 0; c < K; ++c)
            if (!std::equal((*this)[c].begin(), (*this)[c].end(), other[c].begin()))
                return false;
        return true;
    }

    void swap(ComponentBlock& other) noexcept
    {
        m_data.swap(other.m_data);
        std::swap(m_size, other.m_size);
        std::swap(m_stride, other.m_stride);
    }

private:
    /// n rounded up to a cache line of floats, and to a page of floats once the block is large
    /// enough for the allocator to page align it.
    static std::size_t roundedStride(std::size_t n)
    {
        constexpr std::size_t kLine = 64 / sizeof(float);
        constexpr std::size_t kPage = PageAlignedAllocator<float>::kPage / sizeof(float);
        const std::size_t lines = (n + kLine - 1) / kLine * kLine;
        if (K * lines * sizeof(float) < PageAlignedAllocator<float>::kPageAlignedFrom)
            return lines;
        return (n + kPage - 1) / kPage * kPage;
    }

    void moveTo(std::size_t stride)
    {
        StreamVector<float> block(K * stride);
        for (std::size_t c = 0; c < K; ++c)
            std::copy_n(m_data.data() + c * m_stride, m_size, block.data() + c * stride);
        m_data.swap(block);
        m_stride = stride;
    }

    void assign(const ComponentBlock& other)
    {
        ComponentBlock copy;
        copy.reserve(other.m_size);
        for (std::size_t c = 0; c < K; ++c)
            std::copy(other[c].begin(), other[c].end(), copy.m_data.data() + c * copy.m_stride);
        copy.m_size = other.m_size;
        swap(copy);
    }

    StreamVector<float> m_data; ///< K * m_stride floats
    std::size_t m_size = 0;
    std::size_t m_stride = 0;
};

} // namespace ks::sim

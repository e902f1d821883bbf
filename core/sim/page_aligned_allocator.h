#pragma once

// The allocator of the arrays the step streams (ParticleBuffer, the keyframe's r_i and
// destination): a large array starts on a page boundary, so every such array has the same offset
// modulo 4096. Where the allocator put them depends otherwise on malloc's history — after a large
// temporary is freed glibc serves big arrays from the heap at arbitrary offsets — and arrays whose
// offsets differ by a few hundred bytes modulo 4096 make a load of particle j look like it depends
// on the store of particle i < j to another array ("4K aliasing"): at 1M particles that cost the
// fused step about a third of its speed (core/README.md, "The hot loop").

#include <cstddef>
#include <new>
#include <vector>

namespace ks::sim {

template <class T>
struct PageAlignedAllocator
{
    using value_type = T;
    static constexpr std::size_t kPage = 4096;
    /// Arrays smaller than this are cache-line aligned only (a page each would waste memory).
    static constexpr std::size_t kPageAlignedFrom = 64 * 1024;

    PageAlignedAllocator() noexcept = default;
    template <class U>
    PageAlignedAllocator(const PageAlignedAllocator<U>&) noexcept
    {
    }

    static constexpr std::align_val_t alignmentFor(std::size_t bytes)
    {
        return std::align_val_t{bytes >= kPageAlignedFrom ? kPage : 64};
    }
    T* allocate(std::size_t n)
    {
        if (n > std::size_t(-1) / sizeof(T))
            throw std::bad_array_new_length();
        return static_cast<T*>(::operator new(n * sizeof(T), alignmentFor(n * sizeof(T))));
    }
    void deallocate(T* p, std::size_t n) noexcept { ::operator delete(p, n * sizeof(T), alignmentFor(n * sizeof(T))); }

    template <class U>
    bool operator==(const PageAlignedAllocator<U>&) const noexcept
    {
        return true;
    }
};

/// A std::vector whose storage is page aligned when large (see above).
template <class T>
using StreamVector = std::vector<T, PageAlignedAllocator<T>>;

} // namespace ks::sim

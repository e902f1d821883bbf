#pragma once

#include "document/json_reading.h"
#include "document/limits.h"

#include <QJsonValue>
#include <QString>

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace ks::doc {

/// What kind of value a field holds; the editor picks its widget by it.
enum class FieldType {
    Real,      ///< double
    Integer,   ///< whole number
    Bool,
    Enum,      ///< one of `options` (JSON: its name)
    Color,     ///< linear RGBA, each in [0, 1]
    Vec2,      ///< [x, y]
    Vec3,      ///< [x, y, z]
    Frames,    ///< a time in frames, on the step grid of the scene's substeps
    Text,      ///< a string (names, text, file names)
    ShapeRef,  ///< the id of a shape
    SourceRef, ///< the id of a source
    Curve,     ///< samples in [lo, hi], evenly spaced over [0, 1]
    Custom,    ///< lists and polygons: read and written by the field's own functions
};

/// Up to four components: Color, Vec2 and Vec3 values.
using Components = std::array<double, 4>;

/// A field's value: double (Real, Frames), int64 (Integer, Enum, ShapeRef, SourceRef), bool, QString
/// (Text), Components (Color, Vec2, Vec3), samples (Curve); monostate is "unset" (optional fields).
using FieldValue = std::variant<std::monostate, double, std::int64_t, bool, QString, Components, std::vector<double>>;

/// One JSON spelling of an enum value.
struct EnumOption
{
    const char* json;
    int value;
};
using EnumOptions = std::vector<EnumOption>;

/// Everything about a field but how to reach it: what the reader, the writer, the range checks,
/// the docs and the inspector need.
struct FieldInfo
{
    const char* key;   ///< JSON key path inside the item (hold.stiffness: "stiffness" inside "hold")
    const char* label; ///< what an artist reads ("Hold stiffness"), UTF-8
    /// One sentence on what the value does and means, in an artist's words (the inspector's
    /// tooltip, the docs' field reference); never the label again. UTF-8.
    const char* help = "";
    FieldType type = FieldType::Real;
    const char* unit = ""; ///< UTF-8 ("1/s²"), "" when none
    double lo = -kMaxCoordinate; ///< numbers (each component of vectors), curve samples
    double hi = kMaxCoordinate;
    bool loOpen = false; ///< lo itself is refused (> lo)
    bool hiOpen = false; ///< hi itself is refused (< hi)
    const EnumOptions& (*options)() = nullptr; ///< Enum
    bool optional = false; ///< may be unset: left out of the file
    bool required = false; ///< must be in the file when it applies (and is always written)
    const char* section = ""; ///< the inspector's heading for it ("Hold", "Plausibility")
    bool fixed = false;       ///< set when the item is made, never edited (ids)
    /// Belongs to one variant of the item only (a shape's text, SVG or image data): refused in a
    /// file, and not written, where it does not apply. Other fields keep their value where they do
    /// not apply (a hold on an attribute keyframe is kept, written and read back, just not shown).
    bool strict = false;
    bool cosmetic = false; ///< nothing the simulation reads changes with it (names): no re-simulation
    /// Tuning most scenes leave alone (paper parameters such as r min): the inspector shows it
    /// under a collapsed "Advanced" heading after the other rows.
    bool advanced = false;
    /// Can hold an animation instead of a plain value (issue 25; Real, Vec2, Vec3, Color fields of
    /// items with an `animations` member): the reader takes a plain value exactly as before, or
    /// `{"keys": [...]}` (document/animation_json.h), and the writer writes what the item holds.
    bool animatable = false;
    /// Text fields naming a file (an asset, relative to the document): the QFileDialog name filter
    /// of the file the inspector's "Choose..." button picks ("Images (*.png)"); null: plain text.
    const char* fileFilter = nullptr;
};

/// What a value's checks depend on beyond the value (frames must lie on the step grid).
struct FieldContext
{
    int substeps = 1;
};

/// A field of items of type T: its description and how to reach it.
template <typename T>
struct Field
{
    FieldInfo info;
    FieldValue (*get)(const T&) = nullptr;
    void (*set)(T&, const FieldValue&) = nullptr;
    /// Whether the field means something for this item (a hold for a position keyframe, not for an
    /// attribute one); nullptr: for every item. The inspector shows only the fields that apply;
    /// required fields are required only where they apply.
    bool (*applies)(const T&) = nullptr;
    /// Custom fields: their own JSON, read into the item (throwing DocumentError at `path`) and
    /// written from it (Undefined: left out).
    void (*read)(T&, const QJsonValue&, const QString& path) = nullptr;
    QJsonValue (*write)(const T&) = nullptr;

    bool appliesTo(const T& item) const { return !applies || applies(item); }
};

namespace field_detail {

template <typename M>
struct IsOptional : std::false_type {};
template <typename M>
struct IsOptional<std::optional<M>> : std::true_type {};

template <typename M>
FieldValue toValue(const M& m)
{
    if constexpr (std::is_same_v<M, bool>)
        return m;
    else if constexpr (std::is_enum_v<M>)
        return static_cast<std::int64_t>(m);
    else if constexpr (std::is_integral_v<M>)
        return static_cast<std::int64_t>(m);
    else if constexpr (std::is_floating_point_v<M>)
        return static_cast<double>(m);
    else if constexpr (std::is_same_v<M, std::string>)
        return QString::fromStdString(m);
    else if constexpr (std::is_same_v<M, QString> || std::is_same_v<M, std::vector<double>>
                       || std::is_same_v<M, Components>)
        return m;
    else if constexpr (IsOptional<M>::value)
        return m ? toValue(*m) : FieldValue{};
    else {
        Components c{};
        for (int i = 0; i < static_cast<int>(M::SizeAtCompileTime); ++i)
            c[static_cast<std::size_t>(i)] = m[i];
        return c;
    }
}

template <typename M>
void fromValue(const FieldValue& v, M& m)
{
    if constexpr (std::is_same_v<M, bool>)
        m = std::get<bool>(v);
    else if constexpr (std::is_enum_v<M> || std::is_integral_v<M>)
        m = static_cast<M>(std::get<std::int64_t>(v));
    else if constexpr (std::is_floating_point_v<M>)
        m = static_cast<M>(std::get<double>(v));
    else if constexpr (std::is_same_v<M, std::string>)
        m = std::get<QString>(v).toStdString();
    else if constexpr (std::is_same_v<M, QString> || std::is_same_v<M, std::vector<double>>
                       || std::is_same_v<M, Components>)
        m = std::get<M>(v);
    else if constexpr (IsOptional<M>::value) {
        if (std::holds_alternative<std::monostate>(v)) {
            m.reset();
        } else {
            typename M::value_type x{};
            fromValue(v, x);
            m = x;
        }
    } else {
        const Components& c = std::get<Components>(v);
        for (int i = 0; i < static_cast<int>(M::SizeAtCompileTime); ++i)
            m[i] = c[static_cast<std::size_t>(i)];
    }
}

} // namespace field_detail

/// A field stored in a (nested) data member: member<Keyframe, &Keyframe::hold, &Hold::stiffness>.
template <typename T, auto... Members>
constexpr Field<T> member(FieldInfo info, bool (*applies)(const T&) = nullptr)
{
    Field<T> f{info};
    f.get = [](const T& item) -> FieldValue { return field_detail::toValue((item .* ... .* Members)); };
    f.set = [](T& item, const FieldValue& v) { field_detail::fromValue(v, (item .* ... .* Members)); };
    f.applies = applies;
    return f;
}

/// The options of an enum whose JSON names are `Names()` (document/scene_enums.h).
template <typename E, EnumNames<E> (*Names)()>
const EnumOptions& enumOptions()
{
    static const EnumOptions options = [] {
        EnumOptions out;
        for (const auto& [json, value] : Names())
            out.push_back({json, static_cast<int>(value)});
        return out;
    }();
    return options;
}

} // namespace ks::doc

#include "geometry/mesh_soup_reader.h"

#include "geometry/shape_error.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace ks::geometry {
namespace {

using Polygon = std::vector<std::size_t>;

[[noreturn]] void refuse(const std::string& format, const std::string& detail)
{
    throw ShapeError("cannot read the " + format + " mesh: " + detail);
}

bool isSpace(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

/// A read position in the file's bytes.
struct Cursor
{
    std::string_view bytes;
    std::size_t pos = 0;

    std::size_t remaining() const { return bytes.size() - pos; }
    bool atEnd() const { return pos >= bytes.size(); }

    /// The next whitespace-separated token, or empty at the end.
    std::string_view token()
    {
        while (pos < bytes.size() && isSpace(bytes[pos]))
            ++pos;
        const std::size_t begin = pos;
        while (pos < bytes.size() && !isSpace(bytes[pos]))
            ++pos;
        return bytes.substr(begin, pos - begin);
    }

    /// The rest of the current line (without its end), moving past it; nullopt-like empty view
    /// and atEnd() at the end.
    std::string_view line()
    {
        const std::size_t begin = pos;
        std::size_t end = bytes.find('\n', pos);
        if (end == std::string_view::npos)
            end = bytes.size();
        pos = std::min(end + 1, bytes.size());
        std::string_view l = bytes.substr(begin, end - begin);
        if (!l.empty() && l.back() == '\r')
            l.remove_suffix(1);
        return l;
    }
};

/// Splits a line at spaces and tabs (and stray carriage returns), dropping a `#` comment when
/// `comments` says so.
void splitLine(std::string_view line, std::vector<std::string_view>& out, bool comments)
{
    out.clear();
    if (comments)
        if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
            line = line.substr(0, hash);
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isSpace(line[i]))
            ++i;
        const std::size_t begin = i;
        while (i < line.size() && !isSpace(line[i]))
            ++i;
        if (i > begin)
            out.push_back(line.substr(begin, i - begin));
    }
}

template <typename T>
bool parseNumber(std::string_view s, T& out)
{
    if (!s.empty() && s.front() == '+')
        s.remove_prefix(1);
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && end == s.data() + s.size();
}

bool parseCount(std::string_view s, long long& out)
{
    return parseNumber(s, out);
}

/// The triangles the faces read so far will make (a face of k >= 3 corners makes k - 2), checked
/// against kMaxMeshTriangles as each face is read.
struct TriangleBudget
{
    std::string format;
    std::size_t triangles = 0;

    /// Room for one more face of `corners` corners, before its corners are stored.
    void add(unsigned long long corners, std::size_t face)
    {
        if (corners < 3)
            return;
        if (corners - 2 > kMaxMeshTriangles - triangles)
            refuse(format, "face " + std::to_string(face) + " makes more than the limit of " +
                               std::to_string(kMaxMeshTriangles) + " triangles");
        triangles += static_cast<std::size_t>(corners - 2);
    }
};

void checkVertexCount(const std::string& format, unsigned long long count)
{
    if (count > kMaxMeshVertices)
        refuse(format, "it has more than the limit of " + std::to_string(kMaxMeshVertices) + " vertices");
}

// ---------------------------------------------------------------------------------------------- OBJ

MeshSoup readObj(std::string_view bytes)
{
    const std::string format = "obj";
    if (bytes.substr(0, 3) == "\xEF\xBB\xBF")
        bytes.remove_prefix(3);
    MeshSoup soup;
    TriangleBudget budget{format};
    std::vector<std::array<double, 3>> rawColors;
    bool allColored = true;
    double maxColor = 0.0;
    Cursor in{bytes};
    std::vector<std::string_view> tokens;
    std::size_t lineNo = 0, faceNo = 0;
    while (!in.atEnd()) {
        ++lineNo;
        splitLine(in.line(), tokens, true);
        if (tokens.empty())
            continue;
        const std::string_view key = tokens[0];
        if (key == "v") {
            double c[6] = {};
            std::size_t n = 0;
            for (; n < 6 && n + 1 < tokens.size(); ++n)
                if (!parseNumber(tokens[n + 1], c[n]))
                    break;
            if (n < 3)
                refuse(format, "line " + std::to_string(lineNo) + ": a vertex needs three numbers");
            checkVertexCount(format, soup.points.size() + 1);
            soup.points.emplace_back(c[0], c[1], c[2]);
            if (n == 6 && allColored) {
                rawColors.push_back({c[3], c[4], c[5]});
                maxColor = std::max({maxColor, c[3], c[4], c[5]});
            } else {
                allColored = false;
            }
        } else if (key == "f") {
            budget.add(tokens.size() - 1, faceNo++);
            if (tokens.size() < 4)
                continue;
            Polygon poly;
            poly.reserve(tokens.size() - 1);
            for (std::size_t k = 1; k < tokens.size(); ++k) {
                const std::string_view t = tokens[k];
                long long index = 0;
                if (!parseCount(t.substr(0, t.find('/')), index) || index == 0)
                    refuse(format, "line " + std::to_string(lineNo) + ": '" + std::string(t.substr(0, 40)) +
                                       "' is not a vertex number");
                // Negative numbers count back from the last vertex read.
                const long long resolved = index > 0 ? index - 1 : static_cast<long long>(soup.points.size()) + index;
                if (resolved < 0)
                    refuse(format, "line " + std::to_string(lineNo) + ": vertex " + std::to_string(index) +
                                       " comes before the first vertex");
                poly.push_back(static_cast<std::size_t>(resolved));
            }
            soup.polygons.push_back(std::move(poly));
        }
        // vt, vn, l, p, o, g, s, usemtl, mtllib and the rest say nothing about the surface.
    }
    if (allColored && !rawColors.empty() && rawColors.size() == soup.points.size()) {
        const double scale = maxColor > 1.0 ? 1.0 / 255.0 : 1.0;
        soup.colors.reserve(rawColors.size());
        for (const auto& c : rawColors)
            soup.colors.push_back({std::clamp(c[0] * scale, 0.0, 1.0), std::clamp(c[1] * scale, 0.0, 1.0),
                                   std::clamp(c[2] * scale, 0.0, 1.0), 1.0});
    }
    return soup;
}

// ---------------------------------------------------------------------------------------------- OFF

/// The next line with something on it once `#` comments are dropped; false at the end.
bool nextContentLine(Cursor& in, std::vector<std::string_view>& tokens)
{
    while (!in.atEnd()) {
        splitLine(in.line(), tokens, true);
        if (!tokens.empty())
            return true;
    }
    tokens.clear();
    return false;
}

MeshSoup readOff(std::string_view bytes)
{
    const std::string format = "off";
    Cursor in{bytes};
    std::vector<std::string_view> tokens;
    if (!nextContentLine(in, tokens))
        refuse(format, "no OFF header");
    std::string_view head = tokens[0];
    if (head.size() < 3 || head.substr(head.size() - 3) != "OFF")
        refuse(format, "it does not start with OFF");
    const std::string_view prefix = head.substr(0, head.size() - 3);
    if (prefix.find_first_not_of("STCN") != std::string_view::npos)
        refuse(format, "'" + std::string(head.substr(0, 20)) + "' files (four or more dimensions) are not supported");
    std::size_t next = 1;
    if (next < tokens.size() && tokens[next] == "BINARY")
        refuse(format, "binary OFF is not supported (use ASCII OFF, PLY or STL)");
    // The counts may share the header's line or come on the next one.
    std::vector<std::string_view> countTokens(tokens.begin() + static_cast<std::ptrdiff_t>(next), tokens.end());
    if (countTokens.empty()) {
        if (!nextContentLine(in, tokens))
            refuse(format, "the header has no vertex and face counts");
        countTokens = tokens;
    }
    long long nv = 0, nf = 0;
    if (countTokens.size() < 2 || !parseCount(countTokens[0], nv) || !parseCount(countTokens[1], nf))
        refuse(format, "the header's vertex and face counts are not whole numbers");
    if (nv < 0 || nf < 0)
        refuse(format, "the header's counts are negative (" + std::to_string(nv) + " vertices, " +
                           std::to_string(nf) + " faces)");
    // A vertex takes at least "0 0 0\n", a face at least "0\n".
    const auto left = static_cast<unsigned long long>(in.remaining());
    checkVertexCount(format, static_cast<unsigned long long>(nv));
    if (static_cast<unsigned long long>(nv) > (left + 1) / 6 ||
        static_cast<unsigned long long>(nf) > (left + 1 - 6 * static_cast<unsigned long long>(nv)) / 2)
        refuse(format, "the header names " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                           " faces, more than the " + std::to_string(left) + " bytes after it can hold");
    MeshSoup soup;
    soup.points.reserve(static_cast<std::size_t>(nv));
    for (long long i = 0; i < nv; ++i) {
        double x = 0, y = 0, z = 0;
        if (!nextContentLine(in, tokens) || tokens.size() < 3 || !parseNumber(tokens[0], x) ||
            !parseNumber(tokens[1], y) || !parseNumber(tokens[2], z))
            refuse(format, "vertex " + std::to_string(i) + " is not three numbers");
        soup.points.emplace_back(x, y, z);
    }
    TriangleBudget budget{format};
    for (long long i = 0; i < nf; ++i) {
        long long corners = 0;
        if (!nextContentLine(in, tokens) || !parseCount(tokens[0], corners))
            refuse(format, "face " + std::to_string(i) + " does not start with its number of corners");
        if (corners < 0)
            refuse(format, "face " + std::to_string(i) + " has " + std::to_string(corners) + " corners");
        if (static_cast<unsigned long long>(corners) > tokens.size() - 1)
            refuse(format, "face " + std::to_string(i) + " names " + std::to_string(corners) +
                               " corners, but its line holds " + std::to_string(tokens.size() - 1) + " numbers");
        budget.add(static_cast<unsigned long long>(corners), static_cast<std::size_t>(i));
        if (corners < 3)
            continue;
        Polygon poly(static_cast<std::size_t>(corners));
        for (std::size_t k = 0; k < poly.size(); ++k) {
            long long v = 0;
            if (!parseCount(tokens[k + 1], v) || v < 0)
                refuse(format, "face " + std::to_string(i) + ": '" + std::string(tokens[k + 1].substr(0, 40)) +
                                   "' is not a vertex number");
            poly[k] = static_cast<std::size_t>(v);
        }
        soup.polygons.push_back(std::move(poly));
    }
    return soup;
}

// ---------------------------------------------------------------------------------------------- STL

float littleFloat(const char* p)
{
    std::uint32_t u = 0;
    for (int k = 3; k >= 0; --k)
        u = (u << 8) | static_cast<unsigned char>(p[k]);
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
}

MeshSoup readStl(std::string_view bytes)
{
    const std::string format = "stl";
    MeshSoup soup;
    std::uint64_t binaryCount = 0;
    if (bytes.size() >= 84)
        for (int k = 3; k >= 0; --k)
            binaryCount = (binaryCount << 8) | static_cast<unsigned char>(bytes[80 + static_cast<std::size_t>(k)]);
    const bool binarySized = bytes.size() >= 84 && 84 + 50 * binaryCount == bytes.size();
    const std::size_t firstText = std::min(bytes.find_first_not_of(" \t\r\n"), bytes.size());
    const bool ascii = !binarySized && bytes.substr(firstText, 5) == "solid";
    if (!ascii) {
        if (bytes.size() < 84)
            refuse(format, "a binary STL needs an 84-byte header");
        if (!binarySized)
            refuse(format, "the binary header names " + std::to_string(binaryCount) + " triangles, but the file's " +
                               std::to_string(bytes.size()) + " bytes hold " +
                               std::to_string((bytes.size() - 84) / 50));
        if (binaryCount > kMaxMeshTriangles)
            refuse(format, "it has " + std::to_string(binaryCount) + " triangles, more than the limit of " +
                               std::to_string(kMaxMeshTriangles));
        const auto n = static_cast<std::size_t>(binaryCount);
        soup.points.reserve(3 * n);
        soup.polygons.reserve(n);
        for (std::size_t i = 0; i < n; ++i) {
            const char* facet = bytes.data() + 84 + 50 * i + 12; // after the normal
            for (std::size_t v = 0; v < 3; ++v) {
                const char* p = facet + 12 * v;
                soup.points.emplace_back(littleFloat(p), littleFloat(p + 4), littleFloat(p + 8));
            }
            soup.polygons.push_back({3 * i, 3 * i + 1, 3 * i + 2});
        }
        return soup;
    }
    Cursor in{bytes, firstText};
    in.line(); // "solid name"
    TriangleBudget budget{format};
    Polygon loop;
    std::size_t facet = 0;
    for (std::string_view t = in.token(); !t.empty(); t = in.token()) {
        if (t == "vertex") {
            double c[3] = {};
            for (double& x : c)
                if (!parseNumber(in.token(), x))
                    refuse(format, "facet " + std::to_string(facet) + ": a vertex is not three numbers");
            checkVertexCount(format, soup.points.size() + 1);
            if (loop.size() + 1 > kMaxMeshTriangles - budget.triangles + 2)
                budget.add(loop.size() + 1, facet); // refuses: the loop alone is past the limit
            loop.push_back(soup.points.size());
            soup.points.emplace_back(c[0], c[1], c[2]);
        } else if (t == "endloop") {
            budget.add(loop.size(), facet++);
            if (loop.size() >= 3)
                soup.polygons.push_back(loop);
            loop.clear();
        }
    }
    if (soup.polygons.empty() && soup.points.empty())
        refuse(format, "no facets");
    return soup;
}

// ---------------------------------------------------------------------------------------------- PLY

enum class PlyType
{
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Float32,
    Float64
};

bool plyType(std::string_view name, PlyType& type)
{
    static constexpr std::pair<std::string_view, PlyType> kNames[] = {
        {"char", PlyType::Int8},     {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
        {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},     {"int16", PlyType::Int16},
        {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
        {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
        {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
        {"float64", PlyType::Float64}};
    for (const auto& [n, t] : kNames)
        if (n == name) {
            type = t;
            return true;
        }
    return false;
}

std::size_t plySize(PlyType t)
{
    switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8:
        return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
        return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
        return 4;
    case PlyType::Float64:
        return 8;
    }
    return 1;
}

bool isFloat(PlyType t)
{
    return t == PlyType::Float32 || t == PlyType::Float64;
}

struct PlyProperty
{
    std::string name;
    bool list = false;
    PlyType countType = PlyType::UInt8;
    PlyType type = PlyType::Float32;
};

struct PlyElement
{
    std::string name;
    long long count = 0;
    std::vector<PlyProperty> properties;
};

enum class PlyFormat
{
    Ascii,
    Little,
    Big
};

/// Reads PLY values of the declared types from the data after the header.
struct PlyData
{
    std::string format;
    PlyFormat encoding = PlyFormat::Ascii;
    Cursor in;

    [[noreturn]] void endsEarly(const char* what) const
    {
        std::string detail = "the data ends early, in ";
        detail.append(what);
        refuse(format, detail);
    }

    /// The smallest number of bytes one value can take.
    std::size_t minBytes(PlyType t) const { return encoding == PlyFormat::Ascii ? 2 : plySize(t); }

    double value(PlyType t, const char* what)
    {
        if (encoding == PlyFormat::Ascii) {
            const std::string_view tok = in.token();
            bool ok = false;
            double v = 0.0;
            if (t == PlyType::Float32) {
                float f = 0.0f; // as a float property holds it
                ok = parseNumber(tok, f);
                v = f;
            } else if (isFloat(t)) {
                ok = parseNumber(tok, v);
            } else {
                long long i = 0;
                ok = parseNumber(tok, i);
                v = static_cast<double>(i);
            }
            if (!ok && tok.empty())
                endsEarly(what);
            if (!ok) {
                std::string detail = "'";
                detail.append(tok.substr(0, 40)).append("' is not a number (").append(what).append(")");
                refuse(format, detail);
            }
            return v;
        }
        const std::size_t n = plySize(t);
        if (in.remaining() < n)
            endsEarly(what);
        unsigned char b[8] = {};
        std::memcpy(b, in.bytes.data() + in.pos, n);
        in.pos += n;
        if (encoding == PlyFormat::Big)
            std::reverse(b, b + n);
        auto as = [&b](auto x) {
            std::memcpy(&x, b, sizeof x);
            return static_cast<double>(x);
        };
        switch (t) {
        case PlyType::Int8:
            return as(std::int8_t{});
        case PlyType::UInt8:
            return as(std::uint8_t{});
        case PlyType::Int16:
            return as(std::int16_t{});
        case PlyType::UInt16:
            return as(std::uint16_t{});
        case PlyType::Int32:
            return as(std::int32_t{});
        case PlyType::UInt32:
            return as(std::uint32_t{});
        case PlyType::Float32:
            return as(float{});
        case PlyType::Float64:
            return as(double{});
        }
        return 0.0;
    }

    /// A list's length, checked against the bytes that remain before anything is stored for it.
    std::size_t listCount(const PlyProperty& p, const std::string& where)
    {
        const double n = value(p.countType, where.c_str());
        if (!(n >= 0.0) || n != std::floor(n))
            refuse(format, where + " has a list of " + std::to_string(static_cast<long long>(n)) + " items");
        if (n > static_cast<double>(in.remaining() + 1) / static_cast<double>(minBytes(p.type)))
            refuse(format, where + " has a list of " + std::to_string(static_cast<unsigned long long>(n)) +
                               " items, more than the " + std::to_string(in.remaining()) + " bytes left can hold");
        return static_cast<std::size_t>(n);
    }
};

MeshSoup readPly(std::string_view bytes)
{
    const std::string format = "ply";
    Cursor header{bytes};
    std::vector<std::string_view> tokens;
    splitLine(header.line(), tokens, false);
    if (tokens.size() != 1 || tokens[0] != "ply")
        refuse(format, "it does not start with 'ply' (not a valid ply file)");
    PlyData data;
    data.format = format;
    bool formatSeen = false, ended = false;
    std::vector<PlyElement> elements;
    while (!header.atEnd()) {
        splitLine(header.line(), tokens, false);
        if (tokens.empty() || tokens[0] == "comment" || tokens[0] == "obj_info")
            continue;
        if (tokens[0] == "end_header") {
            ended = true;
            break;
        }
        if (tokens[0] == "format" && tokens.size() >= 2) {
            formatSeen = true;
            if (tokens[1] == "ascii")
                data.encoding = PlyFormat::Ascii;
            else if (tokens[1] == "binary_little_endian")
                data.encoding = PlyFormat::Little;
            else if (tokens[1] == "binary_big_endian")
                data.encoding = PlyFormat::Big;
            else
                refuse(format, "unknown format '" + std::string(tokens[1].substr(0, 40)) + "'");
        } else if (tokens[0] == "element" && tokens.size() == 3) {
            PlyElement e;
            e.name = std::string(tokens[1].substr(0, 100));
            if (!parseCount(tokens[2], e.count))
                refuse(format, "element '" + e.name + "' has no count");
            if (e.count < 0)
                refuse(format, "element '" + e.name + "' has a negative count (" + std::to_string(e.count) + ")");
            elements.push_back(std::move(e));
        } else if (tokens[0] == "property" && !elements.empty()) {
            PlyProperty p;
            bool ok = false;
            if (tokens.size() == 5 && tokens[1] == "list") {
                p.list = true;
                ok = plyType(tokens[2], p.countType) && !isFloat(p.countType) && plyType(tokens[3], p.type);
                p.name = std::string(tokens[4].substr(0, 100));
            } else if (tokens.size() == 3) {
                ok = plyType(tokens[1], p.type);
                p.name = std::string(tokens[2].substr(0, 100));
            }
            if (!ok)
                refuse(format, "property '" + std::string(tokens.back().substr(0, 100)) + "' of element '" +
                                   elements.back().name + "' has an unknown type");
            elements.back().properties.push_back(std::move(p));
        } else {
            refuse(format, "unknown header line '" + std::string(tokens[0].substr(0, 40)) + "'");
        }
    }
    if (!ended || !formatSeen)
        refuse(format, "the header has no format or no end_header");
    data.in = Cursor{bytes, header.pos};

    MeshSoup soup;
    TriangleBudget budget{format};
    std::vector<std::array<double, 3>> rgb;
    bool vertexSeen = false, colored = false;
    for (const PlyElement& e : elements) {
        std::size_t least = 0;
        for (const PlyProperty& p : e.properties)
            least += data.minBytes(p.list ? p.countType : p.type);
        if (least == 0 || e.count == 0)
            continue;
        const auto count = static_cast<unsigned long long>(e.count);
        if (e.name == "vertex" && !vertexSeen)
            checkVertexCount(format, count);
        if (count > (data.in.remaining() + 1) / least)
            refuse(format, "the header names " + std::to_string(count) + " '" + e.name + "' elements, more than the " +
                               std::to_string(data.in.remaining()) + " bytes of data can hold");
        const bool isVertex = e.name == "vertex" && !vertexSeen;
        const bool isFace = e.name == "face";
        int xyz[3] = {-1, -1, -1}, color[3] = {-1, -1, -1}, indices = -1;
        for (std::size_t k = 0; k < e.properties.size(); ++k) {
            const PlyProperty& p = e.properties[k];
            const int ki = static_cast<int>(k);
            if (isVertex && !p.list) {
                for (int a = 0; a < 3; ++a) {
                    if (p.name == std::string(1, char('x' + a)))
                        xyz[a] = ki;
                    if (p.name == (a == 0 ? "red" : a == 1 ? "green" : "blue"))
                        color[a] = ki;
                }
            }
            if (isFace && p.list && (p.name == "vertex_indices" || p.name == "vertex_index") && indices < 0 &&
                !isFloat(p.type))
                indices = ki;
        }
        if (isVertex) {
            if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0)
                refuse(format, "the vertex element has no x, y and z");
            vertexSeen = true;
            colored = color[0] >= 0 && color[1] >= 0 && color[2] >= 0;
            soup.points.reserve(static_cast<std::size_t>(count));
            if (colored)
                rgb.reserve(static_cast<std::size_t>(count));
        }
        std::vector<double> values(e.properties.size());
        Polygon poly;
        for (unsigned long long i = 0; i < count; ++i) {
            for (std::size_t k = 0; k < e.properties.size(); ++k) {
                const PlyProperty& p = e.properties[k];
                if (!p.list) {
                    values[k] = data.value(p.type, e.name.c_str());
                    continue;
                }
                const std::string where = e.name + " " + std::to_string(i);
                const std::size_t n = data.listCount(p, where);
                if (static_cast<int>(k) == indices) {
                    budget.add(n, static_cast<std::size_t>(i));
                    poly.clear();
                    if (n >= 3)
                        poly.reserve(n);
                    for (std::size_t j = 0; j < n; ++j) {
                        const double v = data.value(p.type, where.c_str());
                        if (!(v >= 0.0))
                            refuse(format, where + " names vertex " + std::to_string(static_cast<long long>(v)));
                        poly.push_back(static_cast<std::size_t>(v));
                    }
                    if (n >= 3)
                        soup.polygons.push_back(poly);
                } else {
                    for (std::size_t j = 0; j < n; ++j)
                        (void)data.value(p.type, where.c_str());
                }
            }
            if (isVertex) {
                soup.points.emplace_back(values[static_cast<std::size_t>(xyz[0])],
                                         values[static_cast<std::size_t>(xyz[1])],
                                         values[static_cast<std::size_t>(xyz[2])]);
                if (colored) {
                    std::array<double, 3> c{};
                    for (std::size_t a = 0; a < 3; ++a) {
                        const auto k = static_cast<std::size_t>(color[a]);
                        const double v = values[k];
                        c[a] = isFloat(e.properties[k].type) ? std::clamp(v, 0.0, 1.0) : std::clamp(v / 255.0, 0.0, 1.0);
                    }
                    rgb.push_back(c);
                }
            }
        }
    }
    if (!vertexSeen)
        refuse(format, "it has no vertex element");
    if (colored)
        for (const auto& c : rgb)
            soup.colors.push_back({c[0], c[1], c[2], 1.0});
    return soup;
}

} // namespace

MeshSoup readMeshSoup(std::string_view bytes, const std::string& format)
{
    if (format == "obj")
        return readObj(bytes);
    if (format == "ply")
        return readPly(bytes);
    if (format == "stl")
        return readStl(bytes);
    if (format == "off")
        return readOff(bytes);
    throw ShapeError("unknown mesh format '" + format + "' (OBJ, PLY, STL or OFF)");
}

} // namespace ks::geometry

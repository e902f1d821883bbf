#include "document/wedge.h"

#include "document/document_error.h"
#include "sim/particle_buffer.h"
#include "sim/world.h"

#include <QJsonDocument>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ks::doc {

namespace {

QJsonValue parseScalar(const QString& text)
{
    bool ok = false;
    const qlonglong i = text.toLongLong(&ok);
    if (ok)
        return static_cast<qint64>(i);
    const double d = text.toDouble(&ok);
    if (ok)
        return d;
    if (text == QLatin1String("true") || text == QLatin1String("false"))
        return text == QLatin1String("true");
    return text;
}

/// The last item of a dotted path (strength, of forces[turbulence].strength), for labels.
QString shortName(const QString& path)
{
    return path.section(QLatin1Char('.'), -1);
}

QJsonValue optionalJson(const std::optional<double>& v)
{
    return v ? QJsonValue(*v) : QJsonValue(QJsonValue::Null);
}

std::optional<double> optionalOf(const QJsonValue& v)
{
    return v.isDouble() ? std::optional<double>(v.toDouble()) : std::nullopt;
}

} // namespace

WedgeVary parseWedgeVary(const QString& spec, const Scene& scene)
{
    const qsizetype eq = spec.indexOf(QLatin1Char('='));
    if (eq <= 0)
        throw WedgeError(QStringLiteral("%1: expected PATH=A:B:N or PATH=X,Y,Z (e.g. forces[turbulence].strength=0.5:2:4)")
                             .arg(spec));
    WedgeVary v;
    v.path = spec.left(eq).trimmed();
    const QString values = spec.mid(eq + 1).trimmed();
    try {
        v.field = resolveFieldPath(scene, v.path);
    } catch (const DocumentError& e) {
        throw WedgeError(QString::fromStdString(e.what()));
    }
    const QStringList range = values.split(QLatin1Char(':'));
    if (range.size() == 2 || range.size() == 3) {
        bool okA = false;
        bool okB = false;
        const double a = range[0].toDouble(&okA);
        const double b = range[1].toDouble(&okB);
        if (!okA || !okB || !std::isfinite(a) || !std::isfinite(b))
            throw WedgeError(QStringLiteral("%1: %2 is not a range of numbers (A:B:N)").arg(v.path, values));
        if (range.size() == 2) {
            if (a != std::floor(a) || b != std::floor(b) || b < a)
                throw WedgeError(QStringLiteral("%1: %2: A:B counts whole numbers up from A to B; give a count "
                                                "for others (A:B:N)")
                                     .arg(v.path, values));
            if (b - a + 1 > kMaxWedgeValues)
                throw WedgeError(QStringLiteral("%1: %2 is more than %3 values").arg(v.path, values).arg(kMaxWedgeValues));
            for (double x = a; x <= b; x += 1)
                v.values.append(static_cast<qint64>(x));
        } else {
            bool okN = false;
            const int n = range[2].toInt(&okN);
            if (!okN || n < 1 || n > kMaxWedgeValues)
                throw WedgeError(QStringLiteral("%1: %2: the count N must be a whole number in [1, %3]")
                                     .arg(v.path, values)
                                     .arg(kMaxWedgeValues));
            for (int i = 0; i < n; ++i)
                v.values.append(n == 1 ? a : a + (b - a) * i / (n - 1));
        }
    } else {
        for (const QString& x : values.split(QLatin1Char(',')))
            v.values.append(parseScalar(x.trimmed()));
    }
    return v;
}

QString wedgeValueText(const QJsonValue& v)
{
    if (v.isString())
        return v.toString();
    if (v.isDouble() && v.toVariant().typeId() != QMetaType::LongLong)
        return QString::number(v.toDouble(), 'g', 6);
    return QString::fromUtf8(QJsonDocument(QJsonArray{v}).toJson(QJsonDocument::Compact)).mid(1).chopped(1);
}

int wedgeCombinationCount(const std::vector<WedgeVary>& varies)
{
    long long combinations = 1;
    for (const WedgeVary& v : varies) {
        combinations *= v.values.size();
        if (combinations > kMaxWedgeVariations)
            throw WedgeError(QStringLiteral("more than %1 combinations; vary fewer values").arg(kMaxWedgeVariations));
    }
    return static_cast<int>(combinations);
}

WedgeVariation wedgeVariation(const Scene& scene, const std::vector<WedgeVary>& varies, int index)
{
    WedgeVariation v;
    v.index = index;
    v.scene = scene;
    long long rest = index;
    QStringList label;
    for (std::size_t k = varies.size(); k-- > 0;) {
        const WedgeVary& vary = varies[k];
        const QJsonValue value = vary.values.at(static_cast<qsizetype>(rest % vary.values.size()));
        rest /= vary.values.size();
        try {
            setFieldJson(v.scene, vary.field.kind, vary.field.id, *vary.field.field, value);
        } catch (const DocumentError& e) {
            throw WedgeError(QStringLiteral("%1=%2: %3").arg(vary.path, wedgeValueText(value), QString::fromStdString(e.what())));
        }
        v.values.insert(vary.path, value);
        label.prepend(shortName(vary.path) + QLatin1Char('=') + wedgeValueText(value));
    }
    v.label = label.join(QLatin1Char(' '));
    v.folder = QStringLiteral("v%1").arg(index, 3, 10, QLatin1Char('0'));
    return v;
}

std::optional<WedgeRank> wedgeRankOf(const QString& name)
{
    if (name == QLatin1String("plausibility"))
        return WedgeRank::Plausibility;
    if (name == QLatin1String("smoothness"))
        return WedgeRank::Smoothness;
    if (name == QLatin1String("travel"))
        return WedgeRank::Travel;
    return std::nullopt;
}

QString wedgeRankName(WedgeRank rank)
{
    switch (rank) {
    case WedgeRank::Plausibility:
        return QStringLiteral("plausibility");
    case WedgeRank::Smoothness:
        return QStringLiteral("smoothness");
    case WedgeRank::Travel:
        break;
    }
    return QStringLiteral("travel");
}

bool wedgeTestsPlausibility(const Scene& scene)
{
    return std::any_of(scene.keyframes.begin(), scene.keyframes.end(),
                       [](const Keyframe& k) { return k.plausibility.enabled; });
}

std::optional<double> WedgeScores::score(WedgeRank rank) const
{
    switch (rank) {
    case WedgeRank::Plausibility:
        return plausibility;
    case WedgeRank::Smoothness:
        return smoothness;
    case WedgeRank::Travel:
        break;
    }
    return travel;
}

QJsonObject WedgeScores::toJson() const
{
    QJsonObject o;
    o[QStringLiteral("plausibility")] = optionalJson(plausibility);
    o[QStringLiteral("smoothness")] = optionalJson(smoothness);
    o[QStringLiteral("travel")] = optionalJson(travel);
    o[QStringLiteral("velocityChangeP99")] = velocityChangeP99;
    o[QStringLiteral("meanTravel")] = meanTravel;
    return o;
}

WedgeScores WedgeScores::fromJson(const QJsonObject& json)
{
    WedgeScores s;
    s.plausibility = optionalOf(json.value(QStringLiteral("plausibility")));
    s.smoothness = optionalOf(json.value(QStringLiteral("smoothness")));
    s.travel = optionalOf(json.value(QStringLiteral("travel")));
    s.velocityChangeP99 = json.value(QStringLiteral("velocityChangeP99")).toDouble();
    s.meanTravel = json.value(QStringLiteral("meanTravel")).toDouble();
    return s;
}

void WedgeScorer::addFrame(const sim::ParticleBuffer& p)
{
    // Travel: each particle's path length over the frames, summed in particle order.
    const std::size_t shared = std::min(m_x.size(), p.size());
    for (std::size_t i = 0; i < shared; ++i) {
        const double dx = p.x()[i] - m_x[i];
        const double dy = p.y()[i] - m_y[i];
        const double dz = p.z()[i] - m_z[i];
        m_travel += std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    m_x.assign(p.x().begin(), p.x().end());
    m_y.assign(p.y().begin(), p.y().end());
    m_z.assign(p.z().begin(), p.z().end());
}

WedgeScores WedgeScorer::finish(const sim::World& world, const Scene& scene) const
{
    WedgeScores out;
    double sumG = 0.0;
    int plausible = 0;
    double worstP99 = -1.0;
    for (const Keyframe& k : scene.keyframes) {
        const sim::KeyframeDiagnostics* d = world.keyframeDiagnostics(k.id);
        if (!d)
            continue;
        if (d->evaluations > 0) {
            sumG += d->meanG;
            ++plausible;
        }
        if (d->velocitySamples > 0)
            worstP99 = std::max(worstP99, d->velocityChangeP99);
    }
    if (plausible > 0)
        out.plausibility = sumG / plausible;
    if (worstP99 >= 0) {
        out.velocityChangeP99 = worstP99;
        out.smoothness = 1.0 / (1.0 + worstP99);
    }
    const std::size_t n = world.particles().size();
    if (n > 0) {
        out.meanTravel = m_travel / static_cast<double>(n);
        out.travel = 1.0 / (1.0 + out.meanTravel);
    }
    return out;
}

std::int64_t wedgeThumbnailFrame(const Scene& scene, std::int64_t first, std::int64_t last)
{
    std::int64_t frame = -1;
    for (const Keyframe& k : scene.keyframes)
        if (k.kind == sim::KeyframeKind::Position || k.kind == sim::KeyframeKind::Density) {
            const auto arrival = static_cast<std::int64_t>(std::llround(k.arrival));
            if (arrival >= first && arrival <= last)
                frame = std::max(frame, arrival);
        }
    return frame < 0 ? last : frame;
}

std::vector<std::size_t> wedgeRanking(const std::vector<std::optional<double>>& scores)
{
    std::vector<std::size_t> order(scores.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (scores[a].has_value() != scores[b].has_value())
            return scores[a].has_value();
        return scores[a] && *scores[a] > *scores[b];
    });
    return order;
}

} // namespace ks::doc

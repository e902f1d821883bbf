#pragma once

#include "document/field_path.h"
#include "document/scene.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QString>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

namespace ks::sim {
class ParticleBuffer;
class World;
} // namespace ks::sim

namespace ks::doc {

// Wedges (issue 27): every combination of a few fields' values, each simulated and scored with the
// engine's own diagnostics, ranked best first. One implementation for `keyswarm wedge`, its Slurm
// array (`farm slurm --wedge`, `wedge --gather`) and the editor's Variations dialog, so all three
// give the same scores and the same order.

/// At most this many combinations: a wedge is a contact sheet, not a farm job.
inline constexpr int kMaxWedgeVariations = 400;
/// At most this many values in one vary.
inline constexpr int kMaxWedgeValues = 100;

/// A wedge refused: a one-line message without any option name ("forces[hurricane]: no force ...").
class WedgeError : public std::runtime_error
{
public:
    explicit WedgeError(const QString& message) : std::runtime_error(message.toStdString()), m_message(message) {}
    const QString& message() const { return m_message; }

private:
    QString m_message;
};

/// One varied field: its path (field_path.h), its values as JSON, the field it names.
struct WedgeVary
{
    QString path;
    QJsonArray values;
    FieldAddress field;
};

/// "PATH=A:B:N" (N values evenly from A to B), "PATH=A:B" (the whole numbers from A to B), or
/// "PATH=X,Y,Z" (a list; numbers, true/false, else strings). Throws WedgeError.
WedgeVary parseWedgeVary(const QString& spec, const Scene& scene);

/// A value as a label shows it ("1.5", "58", "linear").
QString wedgeValueText(const QJsonValue& value);

/// One combination: index `index` counts with the last vary fastest.
struct WedgeVariation
{
    int index = 0;
    QJsonObject values; ///< path -> value
    QString label;      ///< "arrival=58 exposure=1.5"
    QString folder;     ///< "v007"
    Scene scene;        ///< the document with the values set
};

/// The number of combinations; WedgeError above kMaxWedgeVariations.
int wedgeCombinationCount(const std::vector<WedgeVary>& varies);
/// Combination `index` of `scene`: its values set with the file reader's checks. Throws WedgeError
/// ("keyframes[6].arrival=3: keyframes[1].arrival: must be after ...") when one is refused.
WedgeVariation wedgeVariation(const Scene& scene, const std::vector<WedgeVary>& varies, int index);

enum class WedgeRank
{
    Plausibility, ///< mean g of the tested paths (needs a keyframe with plausibility.enabled)
    Smoothness,   ///< 1 / (1 + the worst 99th-percentile |dv|/|v|)
    Travel        ///< 1 / (1 + the mean path length)
};
std::optional<WedgeRank> wedgeRankOf(const QString& name);
QString wedgeRankName(WedgeRank rank);
/// True when some keyframe tests plausibility (ranking by it means something).
bool wedgeTestsPlausibility(const Scene& scene);

struct WedgeScores
{
    std::optional<double> plausibility;
    std::optional<double> smoothness;
    std::optional<double> travel;
    double velocityChangeP99 = 0.0;
    double meanTravel = 0.0;

    std::optional<double> score(WedgeRank rank) const;
    QJsonObject toJson() const;
    static WedgeScores fromJson(const QJsonObject& json);
    bool operator==(const WedgeScores&) const = default;
};

/// Gathers the scores of one variation's run: addFrame() after the engine reached each frame of
/// the range, in order; finish() once after the last.
class WedgeScorer
{
public:
    void addFrame(const sim::ParticleBuffer& particles);
    WedgeScores finish(const sim::World& world, const Scene& scene) const;

private:
    std::vector<float> m_x, m_y, m_z;
    double m_travel = 0.0;
};

/// The frame a thumbnail shows: the last position or density keyframe's arrival inside the range,
/// else the range's last frame.
std::int64_t wedgeThumbnailFrame(const Scene& scene, std::int64_t first, std::int64_t last);

/// The order of `scores` best first: higher first, unscored last, ties in index order.
std::vector<std::size_t> wedgeRanking(const std::vector<std::optional<double>>& scores);

} // namespace ks::doc

// Issue 27: the wedge's variations, scores and order (document/wedge.h), shared by `keyswarm wedge`,
// its Slurm array and gather, and the editor's Variations dialog.
#include "document/document_error.h"
#include "document/examples.h"
#include "document/scene_builder.h"
#include "document/wedge.h"
#include "sim/world.h"

#include <QGuiApplication>
#include <QJsonDocument>
#include <QTest>

using namespace ks;

namespace {

doc::Scene smallHowdy()
{
    doc::Scene scene = doc::exampleScene(QStringLiteral("howdy"));
    scene.sources.at(0).def.count = 300;
    for (doc::Keyframe& k : scene.keyframes)
        if (k.id == 6)
            k.plausibility.enabled = true;
    return scene;
}

QString refusal(const QString& spec, const doc::Scene& scene)
{
    try {
        doc::parseWedgeVary(spec, scene);
    } catch (const doc::WedgeError& e) {
        return e.message();
    }
    return {};
}

doc::WedgeScores run(const doc::Scene& scene, int threads, std::int64_t first, std::int64_t last)
{
    sim::WorldOptions options;
    options.threads = threads;
    sim::World world(doc::toSceneDef(scene, doc::exampleDir()), options);
    doc::WedgeScorer scorer;
    for (std::int64_t f = first; f <= last; ++f) {
        world.advanceTo(world.def().grid.frameToStep(f));
        scorer.addFrame(world.particles());
    }
    return scorer.finish(world, scene);
}

} // namespace

class TestWedge : public QObject
{
    Q_OBJECT
private slots:
    void parsesTheThreeSpellings()
    {
        const doc::Scene scene = smallHowdy();
        doc::WedgeVary v = doc::parseWedgeVary(QStringLiteral("forces[turbulence].strength=0.5:2:4"), scene);
        QCOMPARE(v.path, QStringLiteral("forces[turbulence].strength"));
        QCOMPARE(v.field.jsonPath, QStringLiteral("forces[0].strength"));
        QCOMPARE(v.values, (QJsonArray{0.5, 1.0, 1.5, 2.0}));
        v = doc::parseWedgeVary(QStringLiteral("seed=1:3"), scene);
        QCOMPARE(v.values, (QJsonArray{qint64(1), qint64(2), qint64(3)}));
        v = doc::parseWedgeVary(QStringLiteral("keyframes[6].arrival=100, 58,120.5"), scene);
        QCOMPARE(v.values, (QJsonArray{qint64(100), qint64(58), 120.5}));
        QCOMPARE(doc::wedgeValueText(v.values[2]), QStringLiteral("120.5"));
        QCOMPARE(doc::wedgeValueText(v.values[0]), QStringLiteral("100"));
    }

    void refusesBadSpellingsInOneLine()
    {
        const doc::Scene scene = smallHowdy();
        QVERIFY(refusal(QStringLiteral("forces[hurricane].strength=1:2:3"), scene).contains(QStringLiteral("forces[hurricane]")));
        QVERIFY(refusal(QStringLiteral("forces[turbulence].strength=1:2:0"), scene).contains(QStringLiteral("count")));
        QVERIFY(refusal(QStringLiteral("forces[turbulence].strength=0.5:2"), scene).contains(QStringLiteral("A:B:N")));
        QVERIFY(refusal(QStringLiteral("forces[turbulence].strength=a:b:3"), scene).contains(QStringLiteral("not a range")));
        QVERIFY(refusal(QStringLiteral("seed=1:500"), scene).contains(QStringLiteral("more than")));
        QVERIFY(refusal(QStringLiteral("nonsense"), scene).contains(QStringLiteral("PATH=")));
        for (const QString& message : {refusal(QStringLiteral("nonsense"), scene), refusal(QStringLiteral("seed=1:500"), scene)})
            QVERIFY(!message.contains(QLatin1Char('\n')));
        std::vector<doc::WedgeVary> many{doc::parseWedgeVary(QStringLiteral("seed=1:30"), scene),
                                         doc::parseWedgeVary(QStringLiteral("settings.look.exposure=1:2:20"), scene)};
        QVERIFY_THROWS_EXCEPTION(doc::WedgeError, doc::wedgeCombinationCount(many));
    }

    void combinationsCountWithTheLastVaryFastest()
    {
        const doc::Scene scene = smallHowdy();
        const std::vector<doc::WedgeVary> varies{
            doc::parseWedgeVary(QStringLiteral("keyframes[6].arrival=100,120"), scene),
            doc::parseWedgeVary(QStringLiteral("settings.look.exposure=1,1.5,2"), scene)};
        QCOMPARE(doc::wedgeCombinationCount(varies), 6);
        const doc::WedgeVariation v = doc::wedgeVariation(scene, varies, 4);
        QCOMPARE(v.folder, QStringLiteral("v004"));
        QCOMPARE(v.label, QStringLiteral("arrival=120 exposure=1.5"));
        QCOMPARE(v.values.value(QStringLiteral("keyframes[6].arrival")).toInt(), 120);
        QCOMPARE(v.values.value(QStringLiteral("settings.look.exposure")).toDouble(), 1.5);
        QCOMPARE(doc::fieldJson(v.scene, varies[0].field.kind, varies[0].field.id, *varies[0].field.field).toDouble(), 120.0);
        // The scene it came from is untouched.
        QCOMPARE(doc::fieldJson(scene, varies[0].field.kind, varies[0].field.id, *varies[0].field.field).toDouble(), 130.0);
        // A value the file reader refuses names the path, the value and the reason.
        const std::vector<doc::WedgeVary> early{doc::parseWedgeVary(QStringLiteral("keyframes[6].arrival=40"), scene)};
        try {
            doc::wedgeVariation(scene, early, 0);
            QFAIL("an arrival before the activation was accepted");
        } catch (const doc::WedgeError& e) {
            QVERIFY2(e.message().startsWith(QStringLiteral("keyframes[6].arrival=40: keyframes[")), qPrintable(e.message()));
        }
    }

    void ranksBestFirstUnscoredLastTiesInIndexOrder()
    {
        const std::vector<std::optional<double>> scores{0.2, std::nullopt, 0.5, 0.2, 0.9, std::nullopt};
        QCOMPARE(doc::wedgeRanking(scores), (std::vector<std::size_t>{4, 2, 0, 3, 1, 5}));
        QVERIFY(doc::wedgeRanking({}).empty());
        QCOMPARE(doc::wedgeRankOf(QStringLiteral("travel")), std::optional(doc::WedgeRank::Travel));
        QVERIFY(!doc::wedgeRankOf(QStringLiteral("beauty")));
        for (const doc::WedgeRank r : {doc::WedgeRank::Plausibility, doc::WedgeRank::Smoothness, doc::WedgeRank::Travel})
            QCOMPARE(doc::wedgeRankOf(doc::wedgeRankName(r)), std::optional(r));
    }

    void scoresGoThroughJsonUnchanged()
    {
        doc::WedgeScores s;
        s.plausibility = 0.1 + 0.2; // not a short decimal
        s.travel = 1.0 / 3.0;
        s.velocityChangeP99 = 0.06640625;
        s.meanTravel = 1.8204498628233083;
        const QByteArray bytes = QJsonDocument(s.toJson()).toJson();
        const doc::WedgeScores back = doc::WedgeScores::fromJson(QJsonDocument::fromJson(bytes).object());
        QVERIFY(back == s);
        QVERIFY(!back.smoothness);
        QCOMPARE(back.score(doc::WedgeRank::Plausibility), s.plausibility);
    }

    void scoresAreTheSameForAnyThreadCount()
    {
        doc::Scene scene = smallHowdy();
        const doc::WedgeScores one = run(scene, 1, 0, 131);
        const doc::WedgeScores two = run(scene, 2, 0, 131);
        QVERIFY(one.plausibility && one.smoothness && one.travel);
        QVERIFY(one == two);
        QCOMPARE(doc::wedgeThumbnailFrame(scene, 0, 131), std::int64_t{130});
        QCOMPARE(doc::wedgeThumbnailFrame(scene, 0, 120), std::int64_t{120});
        // An arrival three frames after the activation (55) is implausible.
        for (doc::Keyframe& k : scene.keyframes)
            if (k.id == 6)
                k.arrival = 58;
        QVERIFY(*run(scene, 2, 0, 131).plausibility * 5 < *one.plausibility);
    }
};

QTEST_MAIN(TestWedge)
#include "test_wedge.moc"

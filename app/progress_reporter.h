#pragma once

#include <QElapsedTimer>
#include <QString>
#include <cstdint>
#include <cstdio>

namespace ks::app {

/// How an export ended, for the last line of the progress.
struct ProgressSummary
{
    QString text;                          ///< e.g. "240 frames written to out"
    QString status = QStringLiteral("ok"); ///< "ok", "interrupted" or "failed"
    std::int64_t done = 0;                 ///< whole frames written
    std::int64_t total = 0;                ///< frames asked for
    int exitCode = 0;                      ///< what the process exits with
};

/// Export progress on stderr: on a terminal a bar redrawn in place with the ETA, otherwise
/// (a pipe, a log file, CI) plain lines at most every 10 % so logs stay short. In JSON mode (for
/// render-farm managers) one object per finished frame,
///   {"frame":N,"done":k,"total":T,"elapsed_s":S,"eta_s":E}
/// and at the end one summary object,
///   {"status":"ok","done":k,"total":T,"elapsed_s":S,"exit_code":0,"message":"..."}.
class ProgressReporter
{
public:
    enum class Style
    {
        Human, ///< the bar or the lines, chosen by `interactive`
        Json,
        Silent
    };

    /// `interactive` chooses the bar; by default it is isatty(stderr).
    explicit ProgressReporter(QString label, std::FILE* stream = stderr);
    ProgressReporter(QString label, std::FILE* stream, bool interactive);
    ProgressReporter(QString label, std::FILE* stream, Style style);

    /// `done` of `total` frames finished, `etaSeconds` left by the caller's estimate (negative:
    /// estimate from the elapsed time).
    void update(std::int64_t done, std::int64_t total, double etaSeconds = -1.0);
    /// `frame` landed on disk as the `done`-th of `total`, `elapsedSeconds` after the start; a
    /// JSON line in Json style, update() otherwise.
    void frameDone(std::int64_t frame, std::int64_t done, std::int64_t total, double elapsedSeconds,
                   double etaSeconds);
    /// Ends the bar's line (and prints the final count when it was not printed yet).
    void finish(const QString& summary);
    /// finish() with what the JSON summary needs.
    void finish(const ProgressSummary& summary);

    bool interactive() const { return m_interactive; }
    Style style() const { return m_style; }

    /// "1:05" / "12s": a short duration for ETAs.
    static QString formatDuration(double seconds);

private:
    QString m_label;
    std::FILE* m_stream;
    bool m_interactive;
    Style m_style = Style::Human;
    QElapsedTimer m_timer;
    int m_lastDecile = -1;
    qint64 m_lastDrawMs = -1000;
    bool m_barOpen = false;
};

} // namespace ks::app

#pragma once

#include <QElapsedTimer>
#include <QString>
#include <cstdint>
#include <cstdio>

namespace ks::app {

/// Export progress on stderr: on a terminal a bar redrawn in place with the ETA, otherwise
/// (a pipe, a log file, CI) plain lines at most every 10 % so logs stay short.
class ProgressReporter
{
public:
    /// `interactive` chooses the bar; by default it is isatty(stderr).
    explicit ProgressReporter(QString label, std::FILE* stream = stderr);
    ProgressReporter(QString label, std::FILE* stream, bool interactive);

    /// `done` of `total` frames finished, `etaSeconds` left by the caller's estimate (negative:
    /// estimate from the elapsed time).
    void update(std::int64_t done, std::int64_t total, double etaSeconds = -1.0);
    /// Ends the bar's line (and prints the final count when it was not printed yet).
    void finish(const QString& summary);

    bool interactive() const { return m_interactive; }

    /// "1:05" / "12s": a short duration for ETAs.
    static QString formatDuration(double seconds);

private:
    QString m_label;
    std::FILE* m_stream;
    bool m_interactive;
    QElapsedTimer m_timer;
    int m_lastDecile = -1;
    qint64 m_lastDrawMs = -1000;
    bool m_barOpen = false;
};

} // namespace ks::app

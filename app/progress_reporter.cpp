#include "progress_reporter.h"

#include <algorithm>
#include <cmath>
#include <unistd.h>

namespace ks::app {

ProgressReporter::ProgressReporter(QString label, std::FILE* stream)
    : ProgressReporter(std::move(label), stream, isatty(fileno(stream)) != 0)
{}

ProgressReporter::ProgressReporter(QString label, std::FILE* stream, bool interactive)
    : m_label(std::move(label)), m_stream(stream), m_interactive(interactive)
{
    m_timer.start();
}

QString ProgressReporter::formatDuration(double seconds)
{
    if (!std::isfinite(seconds) || seconds < 0.0)
        return QStringLiteral("?");
    const auto s = static_cast<qint64>(std::llround(seconds));
    if (s < 60)
        return QStringLiteral("%1s").arg(s);
    if (s < 3600)
        return QStringLiteral("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
    return QStringLiteral("%1:%2:%3")
        .arg(s / 3600)
        .arg((s / 60) % 60, 2, 10, QLatin1Char('0'))
        .arg(s % 60, 2, 10, QLatin1Char('0'));
}

void ProgressReporter::update(std::int64_t done, std::int64_t total, double etaSeconds)
{
    if (total <= 0)
        return;
    done = std::clamp<std::int64_t>(done, 0, total);
    const double fraction = static_cast<double>(done) / static_cast<double>(total);
    const double elapsed = static_cast<double>(m_timer.elapsed()) / 1000.0;
    if (etaSeconds < 0.0 && done > 0)
        etaSeconds = elapsed / fraction - elapsed;
    const QString eta = etaSeconds >= 0.0 ? formatDuration(etaSeconds) : QStringLiteral("?");
    if (m_interactive) {
        // Redraw at most 10 times a second (and always at the end) so a fast export is not slowed
        // down by the terminal.
        const qint64 now = m_timer.elapsed();
        if (done != total && now - m_lastDrawMs < 100)
            return;
        m_lastDrawMs = now;
        constexpr int kWidth = 30;
        const int filled = static_cast<int>(fraction * kWidth);
        const QString bar = QString(filled, QLatin1Char('#')) + QString(kWidth - filled, QLatin1Char('-'));
        const QString line = QStringLiteral("\r%1 [%2] %3/%4 %5% ETA %6  ")
                                 .arg(m_label, bar)
                                 .arg(done)
                                 .arg(total)
                                 .arg(static_cast<int>(fraction * 100.0), 3)
                                 .arg(eta);
        std::fputs(line.toLocal8Bit().constData(), m_stream);
        std::fflush(m_stream);
        m_barOpen = true;
        return;
    }
    const int decile = static_cast<int>(fraction * 10.0);
    if (decile == m_lastDecile)
        return;
    m_lastDecile = decile;
    const QString line = QStringLiteral("%1: %2/%3 frames (%4%), ETA %5\n")
                             .arg(m_label)
                             .arg(done)
                             .arg(total)
                             .arg(static_cast<int>(fraction * 100.0))
                             .arg(eta);
    std::fputs(line.toLocal8Bit().constData(), m_stream);
    std::fflush(m_stream);
}

void ProgressReporter::finish(const QString& summary)
{
    if (m_barOpen)
        std::fputs("\n", m_stream);
    m_barOpen = false;
    const QString line =
        QStringLiteral("%1: %2 (%3)\n")
            .arg(m_label, summary, formatDuration(static_cast<double>(m_timer.elapsed()) / 1000.0));
    std::fputs(line.toLocal8Bit().constData(), m_stream);
    std::fflush(m_stream);
}

} // namespace ks::app

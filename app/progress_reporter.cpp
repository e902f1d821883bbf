#include "progress_reporter.h"

#include <QJsonArray>
#include <QJsonDocument>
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

ProgressReporter::ProgressReporter(QString label, std::FILE* stream, Style style)
    : ProgressReporter(std::move(label), stream, style == Style::Human && isatty(fileno(stream)) != 0)
{
    m_style = style;
}

namespace {

/// Seconds with millisecond resolution; JSON has no NaN or infinity, so those become -1.
QString jsonSeconds(double seconds)
{
    return QString::number(std::isfinite(seconds) ? seconds : -1.0, 'f', 3);
}

void putLine(std::FILE* stream, const QString& line)
{
    std::fputs((line + QLatin1Char('\n')).toUtf8().constData(), stream);
    std::fflush(stream);
}

} // namespace

void ProgressReporter::frameDone(std::int64_t frame, std::int64_t done, std::int64_t total,
                                 double elapsedSeconds, double etaSeconds)
{
    switch (m_style) {
    case Style::Human:
        update(done, total, etaSeconds);
        return;
    case Style::Silent:
        return;
    case Style::Json:
        // Written by hand so the keys keep this order (QJsonObject sorts them).
        putLine(m_stream,
                QStringLiteral("{\"frame\":%1,\"done\":%2,\"total\":%3,\"elapsed_s\":%4,\"eta_s\":%5}")
                    .arg(frame)
                    .arg(done)
                    .arg(total)
                    .arg(jsonSeconds(elapsedSeconds), jsonSeconds(etaSeconds)));
        return;
    }
}

void ProgressReporter::finish(const ProgressSummary& summary)
{
    if (m_style == Style::Human) {
        finish(summary.text);
        return;
    }
    if (m_style == Style::Silent)
        return;
    // A one-element array is the simplest way to get Qt's escaping of an arbitrary string.
    const QByteArray message = QJsonDocument(QJsonArray{summary.text}).toJson(QJsonDocument::Compact);
    putLine(
        m_stream,
        QStringLiteral("{\"status\":%1,\"done\":%2,\"total\":%3,\"elapsed_s\":%4,\"exit_code\":%5,"
                       "\"message\":%6}")
            .arg(QString::fromUtf8(
                QJsonDocument(QJsonArray{summary.status}).toJson(QJsonDocument::Compact).mid(1).chopped(1)))
            .arg(summary.done)
            .arg(summary.total)
            .arg(jsonSeconds(static_cast<double>(m_timer.elapsed()) / 1000.0))
            .arg(summary.exitCode)
            .arg(QString::fromUtf8(message.mid(1).chopped(1))));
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

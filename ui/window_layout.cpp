#include "window_layout.h"

#include <QGuiApplication>
#include <QMainWindow>
#include <QScreen>
#include <QSettings>

#include <algorithm>

namespace ks::ui {

namespace {

const QString kVersionKey = QStringLiteral("window/layoutVersion");
const QString kGeometryKey = QStringLiteral("window/normalGeometry");
const QString kMaximizedKey = QStringLiteral("window/maximized");
const QString kStateKey = QStringLiteral("window/state");
const QString kRestoringKey = QStringLiteral("window/restoring");
/// What builds before the layout version wrote (QWidget::saveGeometry's bytes).
const QString kOldGeometryKey = QStringLiteral("window/geometry");

constexpr int kMinSide = 320;
constexpr int kMaxSide = 32768;
/// How much of a window must lie on a screen for it to stay where it was (a title bar to grab).
constexpr int kMinVisible = 120;

/// `rect` moved (and shrunk) onto the screen it overlaps most, or the primary one.
QRect ontoAScreen(QRect rect)
{
    const QScreen* best = QGuiApplication::primaryScreen();
    int bestArea = 0;
    for (const QScreen* screen : QGuiApplication::screens()) {
        const QRect overlap = screen->availableGeometry().intersected(rect);
        const int area = overlap.isValid() ? overlap.width() * overlap.height() : 0;
        if (area > bestArea) {
            best = screen;
            bestArea = area;
        }
    }
    if (!best)
        return rect;
    const QRect room = best->availableGeometry();
    const QRect overlap = room.intersected(rect);
    if (overlap.width() >= std::min(kMinVisible, room.width()) && overlap.height() >= std::min(kMinVisible, room.height())
        && rect.width() <= room.width() && rect.height() <= room.height())
        return rect;
    rect.setSize(rect.size().boundedTo(room.size()));
    rect.moveCenter(room.center());
    return rect;
}

} // namespace

WindowLayout::WindowLayout(QSettings& settings)
{
    const bool any = settings.contains(kStateKey) || settings.contains(kGeometryKey) || settings.contains(kOldGeometryKey);
    if (!any)
        return;
    if (settings.value(kRestoringKey).toBool()) {
        drop(settings, QObject::tr("The saved window layout was reset: the last start stopped while restoring it."));
        return;
    }
    bool versionOk = false;
    const int version = settings.value(kVersionKey).toInt(&versionOk);
    if (!versionOk || version != kVersion) {
        drop(settings, QObject::tr("The window layout saved by another version of Keyswarm was reset."));
        return;
    }
    const QVariant geometry = settings.value(kGeometryKey);
    const QRect rect = geometry.canConvert<QRect>() ? geometry.toRect() : QRect();
    if (!rect.isValid() || rect.width() < kMinSide || rect.height() < kMinSide || rect.width() > kMaxSide
        || rect.height() > kMaxSide || std::abs(rect.x()) > kMaxSide || std::abs(rect.y()) > kMaxSide) {
        drop(settings, QObject::tr("The saved window layout was damaged and was reset."));
        return;
    }
    m_geometry = rect;
    m_maximized = settings.value(kMaximizedKey).toBool();
    m_state = settings.value(kStateKey).toByteArray();
}

void WindowLayout::drop(QSettings& settings, const QString& why)
{
    for (const QString& key : {kVersionKey, kGeometryKey, kMaximizedKey, kStateKey, kRestoringKey, kOldGeometryKey})
        settings.remove(key);
    settings.sync();
    m_geometry = {};
    m_maximized = false;
    m_state.clear();
    m_note = why;
}

void WindowLayout::applyGeometry(QMainWindow* window) const
{
    if (!m_geometry.isValid()) {
        window->resize(kDefaultSize);
        return;
    }
    window->setGeometry(ontoAScreen(m_geometry));
}

bool WindowLayout::applyState(QMainWindow* window, QSettings& settings)
{
    if (m_state.isEmpty())
        return true;
    settings.setValue(kRestoringKey, true);
    settings.sync();
    if (window->restoreState(m_state, kVersion))
        return true;
    drop(settings, QObject::tr("The saved window layout did not fit this version's panels and was reset."));
    return false;
}

void WindowLayout::confirm(QSettings& settings)
{
    if (!settings.contains(kRestoringKey))
        return;
    settings.remove(kRestoringKey);
    settings.sync();
}

void WindowLayout::save(const QMainWindow* window, QSettings& settings)
{
    settings.remove(kOldGeometryKey);
    settings.setValue(kVersionKey, kVersion);
    const bool maximized = window->isMaximized() || window->isFullScreen();
    QRect normal = maximized ? window->normalGeometry() : window->geometry();
    if (!normal.isValid() || normal.width() < kMinSide || normal.height() < kMinSide)
        normal = QRect(window->geometry().topLeft(), kDefaultSize); // started maximized: no normal size yet
    settings.setValue(kGeometryKey, normal);
    settings.setValue(kMaximizedKey, maximized);
    settings.setValue(kStateKey, window->saveState(kVersion));
    settings.remove(kRestoringKey);
    settings.sync();
}

} // namespace ks::ui

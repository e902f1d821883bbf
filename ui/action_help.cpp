#include "action_help.h"

#include <QAction>
#include <QDockWidget>
#include <QHash>
#include <QMainWindow>
#include <QMenu>
#include <QToolBar>

namespace ks::ui {

namespace {

/// What each action does, by object name: what the status bar shows while the pointer is on it.
const QHash<QString, QString>& helpTexts()
{
    static const QHash<QString, QString> texts = [] {
        QHash<QString, QString> h;
        const auto add = [&h](const char* name, const QString& text) { h.insert(QString::fromLatin1(name), text); };
        // File
        add("actionNew", QObject::tr("Starts a new scene from a template (smoke forms text, sand, image dissolve, ...)"));
        add("actionOpen", QObject::tr("Opens a .keyswarm scene"));
        add("actionSave", QObject::tr("Saves the scene to its file (asks for a name the first time)"));
        add("actionSaveAs", QObject::tr("Saves the scene under a new name; the editor then works on that file"));
        add("actionExport", QObject::tr("Renders frames (PNG, EXR), particle caches (PLY, CSV), volumes or a preview video"));
        add("actionQuit", QObject::tr("Closes Keyswarm (asks first when there are unsaved changes)"));
        add("actionImportSvg", QObject::tr("Adds the filled area of an SVG drawing as a shape, fitted into the view"));
        add("actionImportImage", QObject::tr("Adds an image as a shape of coloured points, one per kept pixel"));
        add("actionImportMesh", QObject::tr("Adds a 3D model (OBJ, PLY, STL, OFF) as a target shape"));
        add("actionImportAudio", QObject::tr("Sets the scene's soundtrack (WAV, FLAC, Ogg, MP3): its waveform under the ruler, heard while playing and scrubbing"));
        // Edit
        add("actionUndo", QObject::tr("Undoes the last change"));
        add("actionRedo", QObject::tr("Redoes the change last undone"));
        add("actionUndoHistory", QObject::tr("Shows the list of changes; click one to go back to it"));
        add("actionCut", QObject::tr("Copies the selected item to the clipboard and removes it"));
        add("actionCopy", QObject::tr("Copies the selected item to the clipboard"));
        add("actionPaste", QObject::tr("Adds the item on the clipboard after the selected one, with a new name"));
        add("actionDuplicate", QObject::tr("Adds a copy of the selected item right after it, with a new name"));
        add("actionDelete", QObject::tr("Removes the selected item (a shape still in use is kept and its users named)"));
        add("actionMoveUp", QObject::tr("Moves the selected item up in its list (later attribute keyframes win)"));
        add("actionMoveDown", QObject::tr("Moves the selected item down in its list"));
        add("actionRename", QObject::tr("Renames the selected item"));
        // Draw
        add("actionToolSelect", QObject::tr("Select, move, scale and rotate items on the canvas; Alt+click picks the next one under the pointer"));
        add("actionToolPolygon", QObject::tr("Draws a polygon: click each corner, close on the first one or press Enter"));
        add("actionToolPen", QObject::tr("Draws a Bézier path: click for a corner, drag for a smooth node, click the first node to close"));
        add("actionToolNodes", QObject::tr("Edits the selected drawn shape's nodes and handles: drag, double-click a segment to add, Delete to remove"));
        add("actionToolRectangle", QObject::tr("Draws a rectangle shape: drag from corner to corner"));
        add("actionToolEllipse", QObject::tr("Draws an ellipse shape: drag its bounding box"));
        add("actionToolText", QObject::tr("Places a text shape: drag the box it fits into (the string and font are in the toolbar)"));
        add("actionToolObstacle", QObject::tr("Draws a circle obstacle: drag from its centre"));
        add("actionToolSourceBall", QObject::tr("Draws a ball source: drag from its centre to its radius"));
        add("actionToolSourceBox", QObject::tr("Draws a box source: drag its rectangle"));
        add("actionToolFreehand", QObject::tr("Draws freehand: a stroke that ends at its start is a region, any other a stroke of the set width"));
        add("actionSnap", QObject::tr("Snaps drawing to the grid, to other shapes' nodes, to the frame and to guides dragged from the rulers"));
        add("actionAddKeyframe", QObject::tr("Adds a keyframe at the playhead that forms the selected shape"));
        add("actionSourceFromShape", QObject::tr("Adds a source whose particles start inside the selected shape"));
        add("actionDensityAreaFromShape", QObject::tr("Adds the selected shape as a target area of the selected density keyframe"));
        // Path
        add("actionPathUnion", QObject::tr("Makes the selected shapes one drawn shape covering all of them"));
        add("actionPathDifference", QObject::tr("Cuts the other selected shapes out of the first one selected"));
        add("actionPathIntersection", QObject::tr("Keeps only the area all the selected shapes cover"));
        add("actionPathExclusion", QObject::tr("Keeps the area an odd number of the selected shapes cover"));
        add("actionAlignLeft", QObject::tr("Moves the selected shapes so their left edges line up with the selection's"));
        add("actionAlignCentre", QObject::tr("Moves the selected shapes so their centres line up on a vertical line"));
        add("actionAlignRight", QObject::tr("Moves the selected shapes so their right edges line up with the selection's"));
        add("actionAlignTop", QObject::tr("Moves the selected shapes so their top edges line up with the selection's"));
        add("actionAlignMiddle", QObject::tr("Moves the selected shapes so their centres line up on a horizontal line"));
        add("actionAlignBottom", QObject::tr("Moves the selected shapes so their bottom edges line up with the selection's"));
        add("actionDistributeHorizontally", QObject::tr("Spaces the selected shapes' centres evenly from left to right"));
        add("actionDistributeVertically", QObject::tr("Spaces the selected shapes' centres evenly from bottom to top"));
        add("actionObjectToPath", QObject::tr("Makes a text or SVG shape a drawn shape whose outline you can edit node by node"));
        add("actionObstacleFromShape", QObject::tr("Adds an obstacle with the selected shape's outline"));
        // Add
        add("actionAddSourceBall", QObject::tr("Adds a source that emits particles inside a ball"));
        add("actionAddSourceBox", QObject::tr("Adds a source that emits particles inside a box"));
        add("actionAddSourceDisk", QObject::tr("Adds a source that emits particles on a flat disk"));
        add("actionAddSourceFromShape", QObject::tr("Adds a source whose particles start inside the selected shape"));
        add("actionAddGravity", QObject::tr("Adds gravity: a steady pull in one direction"));
        add("actionAddWind", QObject::tr("Adds wind: a steady push in one direction"));
        add("actionAddDrag", QObject::tr("Adds drag: the air slows particles down"));
        add("actionAddTurbulence", QObject::tr("Adds turbulence: swirling, changing eddies that make smoke look alive"));
        add("actionAddVortex", QObject::tr("Adds a vortex: particles swirl around an axis"));
        add("actionAddAttractor", QObject::tr("Adds an attractor: particles are pulled toward a point (negative strength pushes away)"));
        add("actionAddBuoyancy", QObject::tr("Adds buoyancy: young, hot smoke rises and slows as it cools"));
        add("actionAddPositionKeyframe", QObject::tr("Adds a keyframe at the playhead that sends particles onto the selected shape"));
        add("actionAddColorKeyframe", QObject::tr("Adds a keyframe that changes the particles' colour"));
        add("actionAddOpacityKeyframe", QObject::tr("Adds a keyframe that changes the particles' opacity"));
        add("actionAddSizeKeyframe", QObject::tr("Adds a keyframe that changes the particles' size"));
        add("actionAddVelocityKeyframe", QObject::tr("Adds a keyframe that changes the particles' velocity"));
        add("actionAddDensityKeyframe", QObject::tr("Adds a keyframe that moves counts of particles into the selected shape's area"));
        add("actionAddCircleObstacle", QObject::tr("Adds a circle particles bounce off, in the middle of the view"));
        add("actionAddPolygonObstacle", QObject::tr("Adds an obstacle with the selected shape's outline"));
        add("actionAddSphereObstacle", QObject::tr("Adds a sphere particles bounce off, in the middle of the view"));
        add("actionAddBoxObstacle", QObject::tr("Adds a box particles bounce off, in the middle of the view"));
        add("actionAddMeshObstacle", QObject::tr("Adds the selected closed mesh as a solid particles bounce off"));
        // View
        add("actionFitView", QObject::tr("Frames the selected item in the viewport; with nothing selected, the export frame"));
        add("actionViewFront", QObject::tr("Looks at the scene from the front, along -z"));
        add("actionViewTop", QObject::tr("Looks at the scene from above, along -y"));
        add("actionViewSide", QObject::tr("Looks at the scene from the side, along -x"));
        add("actionViewPerspective", QObject::tr("Switches the viewport between perspective and orthographic"));
        add("actionFrameParticles", QObject::tr("Frames every shown particle in the viewport"));
        add("actionUseViewAsCamera", QObject::tr("Makes the viewport's view the camera that exports render through"));
        add("actionSetCameraKey", QObject::tr("Keys every render camera field (position, target, up, field of view, orthographic height) at the current frame from the viewport's view, in one undo step"));
        add("actionRemoveCameraKey", QObject::tr("Removes the render camera fields' keys at the current frame"));
        add("actionOverlay", QObject::tr("Shows or hides the playback state, frame and particle count over the viewport"));
        add("actionPreviewFinalLook", QObject::tr("Shows the export's own picture of the frame in the viewport's export frame when the look has lights, blur, glow or sprites (in a turned 3D view, through the view's camera over the whole viewport): the full look when paused, a reduced one while playing"));
        add("actionLightGizmos", QObject::tr("Shows the look's lights on the canvas: drag a bulb to move a point light, an arrow's head to turn a directional light"));
        add("actionShowDestinations", QObject::tr("Shows where the selected keyframe's particles are going, on the canvas"));
        // Playback
        add("actionPlayPause", QObject::tr("Plays or pauses the simulation"));
        add("actionLoop", QObject::tr("Plays from the start (or the in point) again after the end"));
        add("actionStepForward", QObject::tr("Goes one frame forward"));
        add("actionStepBackward", QObject::tr("Goes one frame back"));
        add("actionGoToStart", QObject::tr("Goes to the first frame"));
        add("actionGoToEnd", QObject::tr("Goes to the last frame"));
        add("actionPreviousKey", QObject::tr("Goes to the previous keyframe time (activation or arrival)"));
        add("actionNextKey", QObject::tr("Goes to the next keyframe time (activation or arrival)"));
        add("actionSetIn", QObject::tr("Playback starts at the current frame (the in point)"));
        add("actionSetOut", QObject::tr("Playback ends at the current frame (the out point)"));
        add("actionClearRange", QObject::tr("Plays the whole scene again"));
        add("actionMarkersFromOnsets", QObject::tr("Puts a marker at each onset (a hit, a note's start) of the soundtrack; markers there are kept"));
        add("actionMarkersFromBeats", QObject::tr("Puts a marker on each beat of the soundtrack (aubio's tempo tracking); keys snap to them"));
        add("actionAddMarker", QObject::tr("Puts a named marker on the ruler at the current frame; edges and keys snap to it"));
        return h;
    }();
    return texts;
}

QString plainText(const QAction* a)
{
    // As QAction makes its default tooltip: no mnemonic, no ellipsis.
    QString text = a->text();
    text.remove(QLatin1Char('&'));
    if (text.endsWith(QLatin1String("...")))
        text.chop(3);
    return text.trimmed();
}

/// "Saves ... (Ctrl+S)": the tooltip of a toolbar button says the key too.
QString withShortcut(const QString& text, const QAction* a)
{
    if (a->shortcut().isEmpty())
        return text;
    return QObject::tr("%1 (%2)").arg(text, a->shortcut().toString(QKeySequence::NativeText));
}

} // namespace

void describeActions(QMainWindow* window)
{
    // Dock and toolbar toggles first: the loop below gives them their tooltips too.
    for (QDockWidget* dock : window->findChildren<QDockWidget*>()) {
        QAction* toggle = dock->toggleViewAction();
        if (toggle->statusTip().isEmpty() && !helpTexts().contains(toggle->objectName()))
            toggle->setStatusTip(QObject::tr("Shows or hides the %1 panel").arg(dock->windowTitle()));
    }
    for (QToolBar* bar : window->findChildren<QToolBar*>())
        bar->toggleViewAction()->setStatusTip(QObject::tr("Shows or hides the %1 toolbar").arg(bar->windowTitle()));
    for (QAction* a : window->findChildren<QAction*>()) {
        if (a->isSeparator() || a->menu())
            continue;
        QString help = a->statusTip();
        if (help.isEmpty())
            help = helpTexts().value(a->objectName());
        // Where it is made, a tooltip may already say it in full (Play Every Frame).
        if (help.isEmpty() && a->toolTip() != plainText(a))
            help = a->toolTip();
        if (help.isEmpty())
            continue;
        a->setStatusTip(help);
        a->setToolTip(withShortcut(help, a));
    }
}

} // namespace ks::ui

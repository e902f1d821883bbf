#pragma once

class QMainWindow;

namespace ks::ui {

/// Gives every action of the window's menus and toolbars its status tip and tooltip: one sentence
/// on what it does, from one table by the action's object name (the actions are made in several
/// files: main_window, item_actions, item_adder, viewport, help_menu); the tooltip adds the
/// shortcut. An action that already says what it does (a status tip set where it is made) keeps
/// it. Dock and toolbar toggles say which panel they show. Call it once every menu exists.
void describeActions(QMainWindow* window);

} // namespace ks::ui

#pragma once
// Looks for field use: the normal theme, a high-contrast daylight theme (black on white,
// heavy focus frames, readable in sun), and large touch-friendly controls for gloves.
#include <QString>

class QApplication;

namespace sitewalk::gui {

enum class Theme { Normal, Daylight };

Theme themeFromName(const QString& name);
QString themeName(Theme theme);
void applyTheme(QApplication& app, Theme theme, bool large_controls);

}  // namespace sitewalk::gui

#pragma once
// createParamEditor: picks and builds the editor widget for a ParamSpec's type.

#include "widgets/params/param_editor.h"

namespace dojo::widgets {

/// Makes the editor for a spec: Bool → check box; Int → spin box (range, step); Float → line edit
/// with a number validator plus a slider when the range is finite (logarithmic when spec.logScale
/// and min > 0); Enum → combo box of the choices; Vec3 → three spin boxes; IntList / FloatList →
/// line edit parsed like YAML ("[64, 64]"); String → line edit. The caller owns the result.
ParamEditor* createParamEditor(const core::ParamSpec& spec, QWidget* parent = nullptr);

}  // namespace dojo::widgets

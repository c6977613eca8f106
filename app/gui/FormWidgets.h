#pragma once
// Small form widgets shared by the pages: a spin box with its range, unit and object name.

#include <QDoubleSpinBox>

namespace hew::gui {

inline QDoubleSpinBox* doubleSpin(double lo, double hi, double value, int decimals, double step,
                                  const QString& suffix, const QString& objectName) {
  auto* s = new QDoubleSpinBox;
  s->setRange(lo, hi);
  s->setDecimals(decimals);
  s->setSingleStep(step);
  s->setValue(value);
  s->setSuffix(suffix);
  s->setObjectName(objectName);
  return s;
}

}  // namespace hew::gui

#pragma once
// EXPECT_RIGID_NEAR(a, b, degTol, mTol): two rigid transforms agree within a rotation angle
// (degrees) and a translation distance (metres); on failure both transforms and both errors
// are printed, not just a norm.

#include "geometry/Rigid3.h"
#include "geometry/Rotation.h"
#include "geometry/Units.h"

#include <gtest/gtest.h>

#include <sstream>

namespace hew::testing {

inline ::testing::AssertionResult rigidNear(const char* aExpr, const char* bExpr, const char*,
                                            const char*, const geometry::Rigid3& a,
                                            const geometry::Rigid3& b, double degTol, double mTol) {
  const double deg = geometry::angleBetween(a.rotation(), b.rotation()) * geometry::kDegPerRad;
  const double m = (a.translation() - b.translation()).norm();
  if (deg <= degTol && m <= mTol) return ::testing::AssertionSuccess();
  std::ostringstream s;
  s << aExpr << " and " << bExpr << " differ by " << deg << " deg (tolerance " << degTol << ") and "
    << m << " m (tolerance " << mTol << ")\n"
    << aExpr << " =\n"
    << a.matrix() << "\n"
    << bExpr << " =\n"
    << b.matrix();
  return ::testing::AssertionFailure() << s.str();
}

}  // namespace hew::testing

#define EXPECT_RIGID_NEAR(a, b, degTol, mTol) \
  EXPECT_PRED_FORMAT4(::hew::testing::rigidNear, a, b, degTol, mTol)
#define ASSERT_RIGID_NEAR(a, b, degTol, mTol) \
  ASSERT_PRED_FORMAT4(::hew::testing::rigidNear, a, b, degTol, mTol)

#include "src/base/name_table.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "src/control/cec/cec_controller.h"
#include "src/model/noise.h"
#include "src/model/reference.h"
#include "src/scenario/render_settings.h"
#include "src/sim/controller.h"

namespace safetrack {
namespace {

// Every table names each value of its enum (0 to N - 1) once, with names
// that differ, and each name reads back as its value.
template <typename Enum, std::size_t N>
void ExpectComplete(const NameTable<Enum, N>& table) {
  std::set<int> values;
  std::set<std::string_view> names;
  for (const EnumName<Enum>& entry : table) {
    values.insert(static_cast<int>(entry.value));
    names.insert(entry.name);
    EXPECT_EQ(ValueOf(table, entry.name), entry.value) << entry.name;
    EXPECT_EQ(NameOf(table, entry.value), entry.name);
  }
  EXPECT_EQ(values.size(), N);
  EXPECT_EQ(names.size(), N);
  EXPECT_EQ(*values.begin(), 0);
  EXPECT_EQ(*values.rbegin(), static_cast<int>(N) - 1);
  EXPECT_EQ(ValueOf(table, "no such name"), std::nullopt);
}

TEST(NameTableTest, EveryTableIsComplete) {
  ExpectComplete(kControllerKindNames);
  ExpectComplete(kCecSolverNames);
  ExpectComplete(kReferenceKindNames);
  ExpectComplete(kNoiseKindNames);
  ExpectComplete(kRenderViewNames);
  ExpectComplete(kCameraModeNames);
  ExpectComplete(kGlBackendNames);
}

TEST(NameTableTest, NamesAreThoseOfTheFiles) {
  EXPECT_EQ(ToString(ControllerKind::kGpi), "gpi");
  EXPECT_EQ(ToString(CecSolver::kTinySolver), "tiny_solver");
  EXPECT_EQ(ToString(NoiseKind::kNumpyLegacy), "numpy-legacy");
  EXPECT_EQ(ToString(ReferenceKind::kFigure8), "figure8");
  EXPECT_EQ(NamesOf(kRenderViewNames), (std::vector<std::string>{"top", "3d"}));
}

}  // namespace
}  // namespace safetrack

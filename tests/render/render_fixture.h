#pragma once
/// Shared setup of the render tests: model loading (the plant
/// tests/fixtures/mjcf/dehghani_rigid.xml when present, plus our own small test biped with
/// known colours), kinematic posing, and MuJoCo warnings turned into failures.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace fivelink::render::test {

inline std::vector<std::string>& mujocoWarnings() {
  static std::vector<std::string> w;
  return w;
}

inline std::filesystem::path sourceDir() { return FIVELINK_TEST_SOURCE_DIR; }

/// Root of the images the tests write. $FIVELINK_RENDER_TEST_OUT keeps them
/// for inspection; by default a per-process temporary folder, removed at exit
/// (so concurrent test runs never share files).
inline const std::filesystem::path& testOutRoot() {
  struct Root {
    std::filesystem::path path;
    bool keep = false;
    Root() {
      if (const char* env = std::getenv("FIVELINK_RENDER_TEST_OUT"); env && *env) {
        path = env;
        keep = true;
      } else {
        path = std::filesystem::temp_directory_path() / ("fivelink_render_test_" + std::to_string(::getpid()));
      }
      std::filesystem::create_directories(path);
    }
    ~Root() {
      std::error_code ec;
      if (!keep) std::filesystem::remove_all(path, ec);
    }
  };
  static const Root root;
  return root.path;
}

/// Model files the tests run on: the test biped always, the plant if present.
inline std::vector<std::string> renderTestModels() {
  std::vector<std::string> out{(sourceDir() / "tests/render/test_biped.xml").string()};
  const auto plant = sourceDir() / "tests/fixtures/mjcf/dehghani_rigid.xml";
  if (std::filesystem::exists(plant)) out.push_back(plant.string());
  return out;
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

inline ModelPtr loadModel(const std::string& path) {
  char err[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
  if (m == nullptr) throw std::runtime_error("load " + path + ": " + err);
  return ModelPtr(m);
}

/// Both models share the qpos layout (root x, root z, pitch, l_hip, l_knee,
/// r_hip, r_knee). Poses the robot at root x (m), root z offset (m) from its
/// standing pose, and a leg swing phase (rad), then runs mj_forward.
inline void pose(const mjModel* m, mjData* d, double x, double dz, double phase) {
  if (m->nkey > 0) mj_resetDataKeyframe(m, d, 0);
  else mj_resetData(m, d);
  d->qpos[0] += x;
  d->qpos[1] += dz;
  d->qpos[3] = 0.35 * std::sin(phase);
  d->qpos[4] = -0.25 * (1 + std::cos(phase));
  d->qpos[5] = -0.35 * std::sin(phase);
  d->qpos[6] = -0.25 * (1 - std::cos(phase));
  mj_forward(m, d);
}

/// Records every MuJoCo warning; a test fixture checks the list is empty.
class RenderTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    mujocoWarnings().clear();
    mju_user_warning = [](const char* msg) { mujocoWarnings().emplace_back(msg); };
    model_ = loadModel(GetParam());
    data_ = DataPtr(mj_makeData(model_.get()));
  }
  void TearDown() override {
    for (const auto& w : mujocoWarnings()) ADD_FAILURE() << "MuJoCo warning: " << w;
    for (int i = 0; i < mjNWARNING; ++i) EXPECT_EQ(data_->warning[i].number, 0) << "mjData warning " << i;
    mju_user_warning = nullptr;
  }
  /// Output folder for images a human can inspect after the test.
  std::filesystem::path outDir() const {
    const auto name = std::filesystem::path(GetParam()).stem().string();
    auto dir = testOutRoot() / name;
    std::filesystem::create_directories(dir);
    return dir;
  }
  ModelPtr model_;
  DataPtr data_;
};

inline std::string modelName(const ::testing::TestParamInfo<std::string>& info) {
  return std::filesystem::path(info.param).stem().string();
}

}  // namespace fivelink::render::test

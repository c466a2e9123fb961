#pragma once
// MuJoCo as a test oracle (tests only; the product never links it): load a model from XML text through
// MuJoCo's virtual file system, evaluate its smooth dynamics, and read the mass matrix and bias forces.

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace seareq::test {

// "%.17g": doubles written into MJCF/URDF text read back exactly.
inline std::string exact(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

// A compiled MuJoCo model with one data block. Throws std::runtime_error with MuJoCo's message when the XML
// (MJCF, or URDF: MuJoCo reads both) does not compile.
class Mujoco {
 public:
  // file_name tells MuJoCo the format and must end in .xml or .urdf.
  Mujoco(const std::string& xml, const std::string& file_name) {
    auto vfs = std::make_unique<mjVFS>();  // ~MBs of fixed arrays: not on the stack
    mj_defaultVFS(vfs.get());
    if (mj_makeEmptyFileVFS(vfs.get(), file_name.c_str(), static_cast<int>(xml.size())) != 0) {
      throw std::runtime_error("MuJoCo VFS: cannot add " + file_name);
    }
    const int index = mj_findFileVFS(vfs.get(), file_name.c_str());
    std::memcpy(vfs->filedata[index], xml.data(), xml.size());
    char error[1000] = "";
    model_ = mj_loadXML(file_name.c_str(), vfs.get(), error, sizeof error);
    mj_deleteVFS(vfs.get());
    if (model_ == nullptr) throw std::runtime_error(std::string("MuJoCo: ") + error + "\n" + xml);
    data_ = mj_makeData(model_);
  }
  ~Mujoco() {
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }
  Mujoco(const Mujoco&) = delete;
  Mujoco& operator=(const Mujoco&) = delete;

  const mjModel* model() const { return model_; }
  mjData* data() { return data_; }

  // Sets qpos, qvel, zero controls and forces, and runs mj_forward.
  void forward(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel) {
    set_state(qpos, qvel);
    mj_forward(model_, data_);
  }
  void set_state(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel) {
    if (qpos.size() != model_->nq || qvel.size() != model_->nv) throw std::runtime_error("MuJoCo: state size");
    mj_resetData(model_, data_);
    for (int i = 0; i < model_->nq; ++i) data_->qpos[i] = qpos[i];
    for (int i = 0; i < model_->nv; ++i) data_->qvel[i] = qvel[i];
  }

  // The dense joint-space mass matrix (mj_fullM of qM) after forward().
  Eigen::MatrixXd mass_matrix() const {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> dense(model_->nv, model_->nv);
    mj_fullM(model_, dense.data(), data_->qM);
    return dense;
  }
  // qfrc_bias: Coriolis, centripetal and gravity forces, after forward().
  Eigen::VectorXd bias() const { return Eigen::Map<const Eigen::VectorXd>(data_->qfrc_bias, model_->nv); }
  Eigen::VectorXd qpos() const { return Eigen::Map<const Eigen::VectorXd>(data_->qpos, model_->nq); }
  Eigen::VectorXd qvel() const { return Eigen::Map<const Eigen::VectorXd>(data_->qvel, model_->nv); }

 private:
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
};

}  // namespace seareq::test

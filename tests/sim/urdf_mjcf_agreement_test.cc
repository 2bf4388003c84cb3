// The URDF twin (planner kinematics) agrees with the MJCF physics truth (MuJoCo): joint names,
// axes, limits, masses, link/site frames over random configurations, whole-body COM, keyframes.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "planner/kinematics/forward_kinematics.h"
#include "planner/kinematics/inverse_kinematics.h"
#include "planner/kinematics/robot_model.h"
#include "planner/path/robot_layout.h"

namespace hmp::planner {
namespace {

constexpr int kConfigurations = 2000;
constexpr double kPositionTol = 1e-6;     // m
constexpr double kOrientationTol = 1e-6;  // rad
constexpr double kRelativeTol = 1e-9;

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

class UrdfMjcfAgreementTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string mjcf = std::string(HMP_SOURCE_DIR) + "/models/mhi_humanoid.xml";
    char error[1000] = "";
    m_.reset(mj_loadXML(mjcf.c_str(), nullptr, error, sizeof(error)));
    ASSERT_TRUE(m_) << "mj_loadXML(" << mjcf << "): " << error;
    d_.reset(mj_makeData(m_.get()));
    robot_ = std::make_unique<RobotModel>(
        RobotModel::LoadUrdf(std::string(HMP_SOURCE_DIR) + "/models/mhi_humanoid.urdf"));
  }

  int Id(mjtObj type, const std::string& name) const {
    return mj_name2id(m_.get(), type, name.c_str());
  }

  // Sets qpos from a root pose and the 30 joints, mapping joints by name.
  void SetQpos(const Eigen::Isometry3d& root, const JointVector& q) {
    const int free = Id(mjOBJ_JOINT, kRootJointName);
    mjtNum* qpos = d_->qpos + m_->jnt_qposadr[free];
    const Eigen::Quaterniond quat(root.linear());
    for (int k = 0; k < 3; ++k) qpos[k] = root.translation()[k];
    qpos[3] = quat.w(), qpos[4] = quat.x(), qpos[5] = quat.y(), qpos[6] = quat.z();
    for (int a = 0; a < kNumActuatedJoints; ++a) {
      d_->qpos[m_->jnt_qposadr[Id(mjOBJ_JOINT, ActuatedJointName(a))]] = q[a];
    }
  }

  static Eigen::Isometry3d Pose(const mjtNum* pos, const mjtNum* mat) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
    t.linear() = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(mat);
    return t;
  }

  std::unique_ptr<mjModel, ModelDeleter> m_;
  std::unique_ptr<mjData, DataDeleter> d_;
  std::unique_ptr<RobotModel> robot_;
};

TEST_F(UrdfMjcfAgreementTest, JointNamesAxesAndLimits) {
  int hinges = 0;
  for (int j = 0; j < m_->njnt; ++j) hinges += m_->jnt_type[j] == mjJNT_HINGE;
  EXPECT_EQ(hinges, kNumActuatedJoints);
  for (int a = 0; a < kNumActuatedJoints; ++a) {
    const std::string name = ActuatedJointName(a);
    const int j = Id(mjOBJ_JOINT, name);
    ASSERT_GE(j, 0) << name << " missing in the MJCF";
    const LinkInfo& link = robot_->links()[robot_->ActuatedLink(a)];
    EXPECT_EQ(m_->jnt_type[j], mjJNT_HINGE) << name;
    EXPECT_TRUE(m_->jnt_limited[j]) << name;
    // URDF axes are in the joint frame = child link frame (the origins carry no rotation).
    ASSERT_TRUE(link.joint_origin.linear().isIdentity(1e-15)) << name;
    const Eigen::Vector3d axis(m_->jnt_axis[3 * j], m_->jnt_axis[3 * j + 1],
                               m_->jnt_axis[3 * j + 2]);
    EXPECT_LT((axis - link.axis).norm(), 1e-12) << name;
    EXPECT_NEAR(m_->jnt_range[2 * j], link.lower, 1e-9) << name;
    EXPECT_NEAR(m_->jnt_range[2 * j + 1], link.upper, 1e-9) << name;
    // Same body, same parent.
    const int body = m_->jnt_bodyid[j];
    EXPECT_EQ(mj_id2name(m_.get(), mjOBJ_BODY, body), link.name) << name;
    EXPECT_EQ(mj_id2name(m_.get(), mjOBJ_BODY, m_->body_parentid[body]),
              robot_->links()[link.parent].name)
        << name;
  }
}

TEST_F(UrdfMjcfAgreementTest, MassesAndInertias) {
  EXPECT_NEAR(mj_getTotalmass(m_.get()), robot_->total_mass(), kRelativeTol * robot_->total_mass());
  EXPECT_NEAR(robot_->total_mass(), 150.0, 1e-9);
  int bodies = 0;
  for (const LinkInfo& link : robot_->links()) {
    const int b = Id(mjOBJ_BODY, link.name);
    if (b < 0) {
      EXPECT_EQ(link.mass, 0.0) << link.name << ": a massive URDF link must be an MJCF body";
      continue;
    }
    ++bodies;
    EXPECT_NEAR(m_->body_mass[b], link.mass, kRelativeTol * link.mass) << link.name;
    const Eigen::Vector3d ipos(m_->body_ipos[3 * b], m_->body_ipos[3 * b + 1],
                               m_->body_ipos[3 * b + 2]);
    EXPECT_LT((ipos - link.com).norm(), 1e-12) << link.name;
    // Inertias are diagonal in both; MuJoCo may reorder principal axes, so compare sorted.
    Eigen::Vector3d mj(m_->body_inertia[3 * b], m_->body_inertia[3 * b + 1],
                       m_->body_inertia[3 * b + 2]);
    Eigen::Vector3d ur = link.inertia.diagonal();
    std::sort(mj.data(), mj.data() + 3);
    std::sort(ur.data(), ur.data() + 3);
    EXPECT_LT((mj - ur).norm(), 1e-9 * std::max(1.0, ur.norm())) << link.name;
  }
  EXPECT_EQ(bodies, m_->nbody - 1);  // every MJCF body but the world
}

TEST_F(UrdfMjcfAgreementTest, RandomConfigurationsAgree) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> pos(-3.0, 3.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  KinematicsData fk(*robot_);
  double max_site_pos = 0, max_site_rot = 0, max_body_pos = 0, max_body_rot = 0, max_com = 0;
  for (int n = 0; n < kConfigurations; ++n) {
    Eigen::Quaterniond quat(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
    quat.normalize();
    const Eigen::Isometry3d root = MakePose(Eigen::Vector3d(pos(rng), pos(rng), pos(rng)), quat);
    JointVector q;
    for (int a = 0; a < kNumActuatedJoints; ++a) {
      q[a] = std::uniform_real_distribution<double>(robot_->lower(a), robot_->upper(a))(rng);
    }
    SetQpos(root, q);
    mj_kinematics(m_.get(), d_.get());
    mj_comPos(m_.get(), d_.get());
    ForwardKinematics(*robot_, root, q, &fk);

    for (int l = 0; l < kNumLimbs; ++l) {
      const Limb limb = static_cast<Limb>(l);
      for (const auto& [name, ours] : {std::make_pair(SoleSiteName(limb), fk.SolePose(limb)),
                                       std::make_pair(HookSiteName(limb), fk.HookPose(limb))}) {
        const int s = Id(mjOBJ_SITE, name);
        ASSERT_GE(s, 0) << name;
        const Eigen::Isometry3d mj = Pose(d_->site_xpos + 3 * s, d_->site_xmat + 9 * s);
        max_site_pos = std::max(max_site_pos, (mj.translation() - ours.translation()).norm());
        max_site_rot = std::max(max_site_rot, RotationDistance(mj.linear(), ours.linear()));
      }
    }
    for (int i = 0; i < robot_->num_links(); ++i) {
      const int b = Id(mjOBJ_BODY, robot_->links()[i].name);
      if (b < 0) continue;  // URDF-only frames (sole/hook) are checked as sites above
      const Eigen::Isometry3d mj = Pose(d_->xpos + 3 * b, d_->xmat + 9 * b);
      max_body_pos =
          std::max(max_body_pos, (mj.translation() - fk.link_pose[i].translation()).norm());
      max_body_rot =
          std::max(max_body_rot, RotationDistance(mj.linear(), fk.link_pose[i].linear()));
    }
    const Eigen::Vector3d mj_com(d_->subtree_com[0], d_->subtree_com[1], d_->subtree_com[2]);
    max_com = std::max(max_com, (mj_com - fk.com).norm() / std::max(1.0, mj_com.norm()));
  }
  std::printf(
      "[agreement] %d configurations: sites max |dp| %.3g m, max angle %.3g rad; "
      "bodies max |dp| %.3g m, max angle %.3g rad; COM max rel %.3g\n",
      kConfigurations, max_site_pos, max_site_rot, max_body_pos, max_body_rot, max_com);
  EXPECT_LT(max_site_pos, kPositionTol);
  EXPECT_LT(max_site_rot, kOrientationTol);
  EXPECT_LT(max_body_pos, kPositionTol);
  EXPECT_LT(max_body_rot, kOrientationTol);
  EXPECT_LT(max_com, kRelativeTol);
}

TEST_F(UrdfMjcfAgreementTest, KeyframesMatchTheMjcf) {
  for (const auto& [name, key] :
       {std::make_pair("stand", StandKeyframe()), std::make_pair("crawl", CrawlKeyframe())}) {
    const int k = Id(mjOBJ_KEY, name);
    ASSERT_GE(k, 0) << name;
    SetQpos(key.root, key.q);
    for (int i = 0; i < m_->nq; ++i) {
      EXPECT_NEAR(d_->qpos[i], m_->key_qpos[k * m_->nq + i], 1e-9) << name << " qpos[" << i << "]";
    }
    // Stand: soles on the floor in MuJoCo too.
    mj_kinematics(m_.get(), d_.get());
    for (Limb limb : {Limb::kLeftLeg, Limb::kRightLeg}) {
      EXPECT_NEAR(d_->site_xpos[3 * Id(mjOBJ_SITE, SoleSiteName(limb)) + 2], 0.0, 1e-9) << name;
    }
  }
}

}  // namespace
}  // namespace hmp::planner

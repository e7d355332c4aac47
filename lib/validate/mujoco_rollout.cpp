#include "lib/validate/mujoco_rollout.hpp"

#include <array>

#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace eigenhand::validate {

namespace {

void silent_warning(const char*) {}

// MuJoCo's parser and compiler share state between calls: load one model at a
// time. Simulation (mj_step on distinct mjData) is thread-safe.
std::mutex& load_mutex() {
  static std::mutex m;
  return m;
}

void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = silent_warning; });
}

void add_vfs_file(mjVFS* vfs, const std::string& name, const std::string& content) {
  if (mj_makeEmptyFileVFS(vfs, name.c_str(), static_cast<int>(content.size())) != 0)
    throw std::runtime_error("MuJoCo VFS: cannot add " + name);
  const int i = mj_findFileVFS(vfs, name.c_str());
  if (i < 0) throw std::runtime_error("MuJoCo VFS: lost " + name);
  std::memcpy(vfs->filedata[i], content.data(), content.size());
}

double angle_between(const mjtNum* q1, const mjtNum* q2) {
  double dot = 0;
  for (int k = 0; k < 4; ++k) dot += q1[k] * q2[k];
  return 2.0 * std::acos(std::min(1.0, std::abs(dot)));
}

}  // namespace

MujocoSim::MujocoSim(const MjcfExport& e) {
  install_handlers();
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  add_vfs_file(vfs.get(), "model.xml", e.xml);
  for (const auto& [file, text] : e.files) add_vfs_file(vfs.get(), file, text);
  char err[2048] = "";
  {
    std::lock_guard<std::mutex> lock(load_mutex());
    m_ = mj_loadXML("model.xml", vfs.get(), err, sizeof err);
  }
  mj_deleteVFS(vfs.get());
  if (!m_) throw std::runtime_error(std::string("MuJoCo could not load the exported model: ") + err);
  d_ = mj_makeData(m_);
  reset();
}

MujocoSim MujocoSim::from_file(const std::string& path) {
  install_handlers();
  MujocoSim s;
  char err[2048] = "";
  {
    std::lock_guard<std::mutex> lock(load_mutex());
    s.m_ = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
  }
  if (!s.m_) throw std::runtime_error(path + ": MuJoCo could not load it: " + err);
  s.d_ = mj_makeData(s.m_);
  s.reset();
  return s;
}

MujocoSim::MujocoSim(MujocoSim&& o) noexcept : m_(o.m_), d_(o.d_) { o.m_ = nullptr, o.d_ = nullptr; }

MujocoSim::~MujocoSim() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

void MujocoSim::reset() {
  const int key = mj_name2id(m_, mjOBJ_KEY, "start");
  if (key >= 0)
    mj_resetDataKeyframe(m_, d_, key);
  else
    mj_resetData(m_, d_);
  mj_forward(m_, d_);
}

int MujocoSim::id(mjtObj type, const std::string& name) const { return mj_name2id(m_, type, name.c_str()); }

bool RolloutSettings::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(close_time > 0) || !(settle_time >= 0) || !(release_time >= 0) || !(gravity_ramp >= 0) || !(hold_time > 0))
    return fail("phase times must be >= 0 (close and hold > 0)");
  if (!(position_tolerance > 0) || !(angle_tolerance > 0) || !(max_drift_velocity > 0))
    return fail("tolerances must be > 0");
  if (!(gravity >= 0)) return fail("gravity must be >= 0");
  if (!(hold_mass >= 0 && std::isfinite(hold_mass))) return fail("hold_mass must be finite and >= 0");
  for (const auto& d : directions)
    if (!(d.norm() > 0) || !d.allFinite()) return fail("gravity directions must be non-zero");
  return true;
}

namespace {

struct Handles {
  std::vector<std::vector<int>> motors;  // per model actuator
  std::vector<int> qpos;                 // per model dof
  int object_body = -1, object_qpos = -1, object_dof = -1;
};

Handles handles(const MujocoSim& sim, const MjcfExport& e) {
  Handles h;
  for (const auto& names : e.actuator_motors) {
    h.motors.emplace_back();
    for (const auto& n : names) {
      const int id = sim.id(mjOBJ_ACTUATOR, n);
      if (id < 0) throw std::runtime_error("exported model lacks the motor " + n);
      h.motors.back().push_back(id);
    }
  }
  for (const auto& n : e.dof_joints) {
    const int j = sim.id(mjOBJ_JOINT, n);
    if (j < 0) throw std::runtime_error("exported model lacks the joint " + n);
    h.qpos.push_back(sim.model()->jnt_qposadr[j]);
  }
  h.object_body = sim.id(mjOBJ_BODY, "object");
  if (h.object_body >= 0) {
    const int j = sim.id(mjOBJ_JOINT, "object");
    h.object_qpos = sim.model()->jnt_qposadr[j];
    h.object_dof = sim.model()->jnt_dofadr[j];
  }
  return h;
}

void set_actuation(const MujocoSim& sim, const Handles& h, const MjcfExport& e, double fraction) {
  for (std::size_t a = 0; a < h.motors.size(); ++a)
    for (int id : h.motors[a]) sim.data()->ctrl[id] = fraction * e.actuator_forces[a];
}

Eigen::VectorXd hand_q(const MujocoSim& sim, const Handles& h) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(h.qpos.size()));
  for (std::size_t i = 0; i < h.qpos.size(); ++i) q[static_cast<Eigen::Index>(i)] = sim.data()->qpos[h.qpos[i]];
  return q;
}

bool unstable(const mjData* d) { return d->warning[mjWARN_BADQACC].number > 0; }

int object_contacts(const mjModel* m, const mjData* d, int ob, double* normal_force) {
  int n = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
    if ((b1 == ob) == (b2 == ob)) continue;
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    if (f[0] <= 0) continue;
    ++n;
    if (normal_force) *normal_force += f[0];
  }
  return n;
}

const char* direction_name(const Eigen::Vector3d& d) {
  static const char* names[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  for (int k = 0; k < 6; ++k) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e[k / 2] = k % 2 ? -1 : 1;
    if ((d - e).norm() < 1e-12) return names[k];
  }
  return "other";
}

}  // namespace

Eigen::VectorXd settle_hand(const MjcfExport& e, double fraction, double seconds) {
  MujocoSim sim(e);
  const Handles h = handles(sim, e);
  set_actuation(sim, h, e, fraction);
  const int steps = static_cast<int>(std::ceil(seconds / sim.model()->opt.timestep));
  for (int k = 0; k < steps; ++k) mj_step(sim.model(), sim.data());
  return hand_q(sim, h);
}

namespace {

// One rollout's state: the simulation, the object's handles, the result so far.
struct Rollout {
  Rollout(const MjcfExport& ex, const RolloutSettings& st)
      : e(ex), s(st), t0(std::chrono::steady_clock::now()), sim(e), m(sim.model()), d(sim.data()), h(handles(sim, e)),
        dt(m->opt.timestep), ob(h.object_body),
        trace_every(s.trace_interval > 0 ? std::max(1, static_cast<int>(std::lround(s.trace_interval / dt))) : 0) {
    for (int k = 0; k < 3; ++k) m->opt.gravity[k] = 0;
  }
  const MjcfExport& e;
  const RolloutSettings& s;
  const std::chrono::steady_clock::time_point t0;
  RolloutResult r;
  MujocoSim sim;
  mjModel* m;
  mjData* d;
  const Handles h;
  const double dt;
  const int ob;
  const int trace_every;

  int steps_of(double seconds) const { return static_cast<int>(std::lround(seconds / dt)); }
  void step() {
    mj_step(m, d);
    ++r.steps;
  }
  Eigen::Vector3d com() const { return Eigen::Vector3d(d->xipos[3 * ob], d->xipos[3 * ob + 1], d->xipos[3 * ob + 2]); }
  void sample(const char* phase, int k, const Eigen::Vector3d& ref, const mjtNum* ref_quat, double actuation) {
    if (!trace_every || (k + 1) % trace_every) return;
    r.trace.push_back({phase, (k + 1) * dt, (com() - ref).norm(), angle_between(d->xquat + 4 * h.object_body, ref_quat),
                       actuation, object_contacts(m, d, h.object_body, nullptr)});
  }
  RolloutResult finish(const std::string& outcome) {
    r.outcome = outcome;
    r.held = outcome == "held";
    r.simulated = r.steps * dt;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }
  // Each phase returns the outcome that ends the rollout there, or "".
  std::string close();
  std::string release();
  std::string gravity();
};

// 1. Close, the object held where it is.
std::string Rollout::close() {
  std::vector<mjtNum> object_qpos(d->qpos + h.object_qpos, d->qpos + h.object_qpos + 7);
  const Eigen::Vector3d start_com = com();
  mjtNum start_quat[4];
  std::copy(d->xquat + 4 * ob, d->xquat + 4 * ob + 4, start_quat);
  const int n_close = steps_of(s.close_time), n_settle = steps_of(s.settle_time);
  // The object's mass and inertia scaled to hold_mass while held (mj_setConst
  // recomputes what depends on them; it works on a scratch mjData, as it
  // moves the state to qpos0).
  const double own_mass = m->body_mass[ob];
  const std::array<mjtNum, 3> own_inertia = {m->body_inertia[3 * ob], m->body_inertia[3 * ob + 1],
                                             m->body_inertia[3 * ob + 2]};
  auto scale_object = [&](double factor) {
    m->body_mass[ob] = factor * own_mass;
    for (int i = 0; i < 3; ++i) m->body_inertia[3 * ob + i] = factor * own_inertia[static_cast<std::size_t>(i)];
    mjData* scratch = mj_makeData(m);
    mj_setConst(m, scratch);
    mj_deleteData(scratch);
  };
  const bool heavy_hold = s.hold_object_while_closing && s.hold_mass > 0 && own_mass > 0;
  if (heavy_hold) scale_object(s.hold_mass / own_mass);
  for (int k = 0; k < n_close + n_settle; ++k) {
    const double a = std::min(1.0, (k + 1) / static_cast<double>(n_close));
    set_actuation(sim, h, e, a);
    step();
    if (s.hold_object_while_closing) {
      std::copy(object_qpos.begin(), object_qpos.end(), d->qpos + h.object_qpos);
      for (int i = 0; i < 6; ++i) d->qvel[h.object_dof + i] = 0;
    }
    if (unstable(d)) return "unstable";
    sample("close", k, start_com, start_quat, a);
  }
  mj_forward(m, d);
  r.q_closed = hand_q(sim, h);
  r.contacts = object_contacts(m, d, ob, &r.contact_normal_force);  // the grip as held
  if (r.contacts == 0) return "no_contact";
  if (heavy_hold) {
    scale_object(1.0);
    mj_forward(m, d);
  }

  return "";
}

// 2. Release, no gravity.
std::string Rollout::release() {
  const Eigen::Vector3d closed_com = com();
  mjtNum closed_quat[4];
  std::copy(d->xquat + 4 * ob, d->xquat + 4 * ob + 4, closed_quat);
  for (int k = 0; k < steps_of(s.release_time); ++k) {
    step();
    sample("release", k, closed_com, closed_quat, 1.0);
    if (unstable(d)) return "unstable";
    r.release_displacement = std::max(r.release_displacement, (com() - closed_com).norm());
    r.release_rotation = std::max(r.release_rotation, angle_between(d->xquat + 4 * ob, closed_quat));
  }
  if (r.release_displacement > s.position_tolerance || r.release_rotation > s.angle_tolerance)
    return "ejected";

  return "";
}

// 3. Gravity along each direction, each from the state after release.
std::string Rollout::gravity() {
  mjData* saved = mj_makeData(m);
  mj_copyData(saved, m, d);
  const Eigen::Vector3d ref_com = com();
  mjtNum ref_quat[4];
  std::copy(d->xquat + 4 * ob, d->xquat + 4 * ob + 4, ref_quat);
  const int n_ramp = steps_of(s.gravity_ramp), n_hold = steps_of(s.hold_time);
  bool bad = false;
  for (const Eigen::Vector3d& dir : s.directions) {
    DirectionResult dr;
    dr.direction = dir.normalized();
    mj_copyData(d, m, saved);
    dr.held = true;
    Eigen::Vector3d mid = ref_com;
    for (int k = 0; k < n_ramp + n_hold; ++k) {
      const double g = s.gravity * (n_ramp > 0 ? std::min(1.0, (k + 1) / static_cast<double>(n_ramp)) : 1.0);
      for (int i = 0; i < 3; ++i) m->opt.gravity[i] = g * dr.direction[i];
      step();
      if (unstable(d)) {
        bad = true;
        dr.held = false;
        break;
      }
      sample(direction_name(dr.direction), k, ref_com, ref_quat, 1.0);
      const Eigen::Vector3d x = com();
      dr.max_displacement = std::max(dr.max_displacement, (x - ref_com).norm());
      dr.max_rotation = std::max(dr.max_rotation, angle_between(d->xquat + 4 * ob, ref_quat));
      dr.seconds_held = (k + 1) * dt;
      if (k == n_ramp + n_hold / 2) mid = x;
      if (k == n_ramp + n_hold - 1 && n_hold > 1) dr.drift_velocity = (x - mid).norm() / ((n_hold - 1 - n_hold / 2) * dt);
      if (dr.max_displacement > s.position_tolerance || dr.max_rotation > s.angle_tolerance) {
        dr.held = false;
        break;
      }
    }
    if (dr.held && dr.drift_velocity > s.max_drift_velocity) dr.held = false;
    r.directions_held += dr.held;
    r.directions.push_back(dr);
    if (bad || (!dr.held && s.stop_at_first_failure)) break;
  }
  for (int i = 0; i < 3; ++i) m->opt.gravity[i] = 0;
  mj_deleteData(saved);
  if (bad) return "unstable";
  return r.directions_held == static_cast<int>(s.directions.size()) ? "held" : "slipped";
}

}  // namespace

RolloutResult run_rollout(const MjcfExport& e, const RolloutSettings& s) {
  std::string why;
  if (!s.IsValid(&why)) throw std::invalid_argument("rollout: " + why);
  if (!e.has_object) throw std::runtime_error("rollout: the exported model has no object");
  Rollout x(e, s);
  std::string end = x.close();
  if (end.empty()) end = x.release();
  if (end.empty()) end = x.gravity();
  return x.finish(end);
}

}  // namespace eigenhand::validate

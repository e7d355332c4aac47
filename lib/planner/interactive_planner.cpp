#include "lib/planner/interactive_planner.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "lib/io/csv_fields.hpp"
#include "lib/io/input_error.hpp"
#include "lib/pool/pool_writer.hpp"

namespace eigenhand::planner {
using io::InputError;

OperatorStream read_operator_stream(const std::string& path, const EigengraspSpace& space) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open file");
  OperatorStream s;
  s.file = path;
  const std::vector<std::string> pose = {"time", "x", "y", "z", "rx", "ry", "rz"};
  // column -> eigengrasp (value columns) / -(eigengrasp + 1) (sigma columns)
  std::vector<int> column;
  std::string line;
  int lineno = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string t = io::csv_trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> f = io::csv_split(t);
    if (!header) {
      header = true;
      for (std::size_t c = 0; c < pose.size(); ++c)
        if (c >= f.size() || f[c] != pose[c])
          throw InputError(path, lineno,
                           "header: column " + std::to_string(c + 1) + " must be '" + pose[c] +
                               "' (time,x,y,z,rx,ry,rz, then NAME,sigma_NAME per eigengrasp)");
      std::vector<int> has_value(static_cast<std::size_t>(space.size()), 0), has_sigma = has_value;
      for (std::size_t c = pose.size(); c < f.size(); ++c) {
        const bool sigma = f[c].rfind("sigma_", 0) == 0;
        const std::string name = sigma ? f[c].substr(6) : f[c];
        int e = -1;
        for (int i = 0; i < space.size(); ++i)
          if (space.names()[static_cast<std::size_t>(i)] == name) e = i;
        if (e < 0) throw InputError(path, lineno, "header: column '" + f[c] + "' names no eigengrasp of the subspace");
        int& seen = (sigma ? has_sigma : has_value)[static_cast<std::size_t>(e)];
        if (seen++) throw InputError(path, lineno, "header: column '" + f[c] + "' appears twice");
        column.push_back(sigma ? -(e + 1) : e);
      }
      for (int i = 0; i < space.size(); ++i)
        if (has_value[static_cast<std::size_t>(i)] != has_sigma[static_cast<std::size_t>(i)])
          throw InputError(path, lineno,
                           "header: eigengrasp '" + space.names()[static_cast<std::size_t>(i)] +
                               "' needs both its amplitude column and sigma_" + space.names()[static_cast<std::size_t>(i)]);
      continue;
    }
    if (f.size() != pose.size() + column.size())
      throw InputError(path, lineno,
                       std::to_string(f.size()) + " fields, the header has " + std::to_string(pose.size() + column.size()));
    OperatorSample o;
    o.line = lineno;
    double v[7];
    for (std::size_t c = 0; c < pose.size(); ++c)
      if (!io::csv_number(f[c], &v[c]))
        throw InputError(path, lineno, pose[c] + ": not a finite number: '" + f[c] + "'");
    o.time = v[0];
    if (o.time < 0) throw InputError(path, lineno, "time: must be >= 0, got " + f[0]);
    if (!s.samples.empty() && o.time < s.samples.back().time)
      throw InputError(path, lineno, "time: " + f[0] + " comes before the previous sample's");
    const Eigen::Vector3d r(v[4], v[5], v[6]);
    // stableNorm: |r|^2 overflows for components near 1e154 and more (fuzz
    // finding 19: a NaN wrist). An angle beyond 1000 rad is no tracker's
    // output and has lost its precision: refused.
    const double angle = r.stableNorm();
    if (!(angle <= 1000.0))
      throw InputError(path, lineno, "rx, ry, rz: a rotation vector of " + pool::format_number(angle) + " rad; at most 1000");
    o.wrist.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    if (angle > 0) o.wrist.linear() = Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
    o.amplitudes.assign(static_cast<std::size_t>(space.size()), std::nullopt);
    std::vector<std::optional<double>> value(static_cast<std::size_t>(space.size())), sigma = value;
    for (std::size_t c = 0; c < column.size(); ++c) {
      const std::string& cell = f[pose.size() + c];
      if (cell.empty()) continue;
      double x = 0;
      const int e = column[c] >= 0 ? column[c] : -column[c] - 1;
      const std::string name = (column[c] >= 0 ? "" : "sigma_") + space.names()[static_cast<std::size_t>(e)];
      if (!io::csv_number(cell, &x)) throw InputError(path, lineno, name + ": not a finite number: '" + cell + "'");
      if (column[c] >= 0) {
        if (x < space.amplitude_min()[e] || x > space.amplitude_max()[e])
          throw InputError(path, lineno,
                           name + ": " + cell + " lies outside the eigengrasp's amplitudes [" +
                               pool::format_number(space.amplitude_min()[e]) + ", " +
                               pool::format_number(space.amplitude_max()[e]) + "]");
        value[static_cast<std::size_t>(e)] = x;
      } else {
        if (x < 0 || x > 1) throw InputError(path, lineno, name + ": a confidence lies in [0, 1], got " + cell);
        sigma[static_cast<std::size_t>(e)] = x;
      }
    }
    for (int e = 0; e < space.size(); ++e) {
      const auto i = static_cast<std::size_t>(e);
      if (value[i].has_value() != sigma[i].has_value())
        throw InputError(path, lineno,
                         "eigengrasp '" + space.names()[i] + "': give its amplitude and sigma together, or neither");
      if (value[i]) o.amplitudes[i] = Target{*value[i], *sigma[i]};
    }
    s.samples.push_back(std::move(o));
  }
  if (!header) throw InputError(path, 0, "empty file: expected the header time,x,y,z,rx,ry,rz[,NAME,sigma_NAME...]");
  if (s.samples.empty()) throw InputError(path, lineno, "no samples after the header");
  return s;
}

namespace {

bool same_pose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) { return a.matrix() == b.matrix(); }

struct Job {
  std::size_t index;
  std::size_t approach;  // wrist moves before it was queued
  Eigen::Isometry3d hand_in_object;
  Eigen::VectorXd posture;
};

}  // namespace

namespace {

void check_settings(const OperatorStream& stream, const InteractiveSettings& settings) {
  if (stream.samples.empty()) throw std::invalid_argument("plan_interactive: the stream has no samples");
  if (!(settings.iterations_per_second > 0) || !std::isfinite(settings.iterations_per_second))
    throw std::invalid_argument("plan_interactive: iterations_per_second must be positive");
  if (settings.candidates_per_run < 1) throw std::invalid_argument("plan_interactive: candidates_per_run must be >= 1");
  if (!settings.planner.cone) throw std::invalid_argument("plan_interactive: the planner settings need a cone search");
  if (settings.planner.annealing.restart_every < 1)
    throw std::invalid_argument("plan_interactive: restart_every must be >= 1 (the runs whose best are queued)");
}

// The planner's settings for one replay: the stream's duration in
// iterations, restarts done by the replay itself.
PlannerSettings replay_settings(const OperatorStream& stream, const InteractiveSettings& settings) {
  const double duration = settings.duration >= 0 ? settings.duration : stream.samples.back().time + 2.0;
  PlannerSettings ps = settings.planner;
  ps.annealing.iterations = std::max(1L, static_cast<long>(std::ceil(duration * settings.iterations_per_second)));
  ps.annealing.restart_every = 0;  // restarted here, with each run's best queued (and when the wrist moves)
  return ps;
}

// One replay: the annealing on the calling thread, the closings of the
// queued pre-grasps on the workers.
class Replay {
 public:
  Replay(const model::HandModel& model, const EigengraspFile& eigengrasps, const sim::HandGeometry& hand,
         const geometry::Mesh& object, const std::string& object_name, const OperatorStream& stream,
         const InteractiveSettings& settings, const sim::ClosingSettings& closing)
      : model_(model), hand_(hand), object_name_(object_name), stream_(stream), settings_(settings), closing_(closing),
        ps_(replay_settings(stream, settings)), restart_(settings.planner.annealing.restart_every),
        problem_(model, eigengrasps, hand, object, ps_), np_(problem_.pose_variables()), k_(eigengrasps.space.size()),
        t0_(std::chrono::steady_clock::now()), annealer_(problem_.annealing_problem(), ps_.annealing),
        run_best_(new_best()) {
    problem_.set_wrist(stream.samples.front().wrist);
  }

  InteractiveResult run(int threads) {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back([this] { work(); });
    apply(0);
    anneal();
    {
      std::lock_guard<std::mutex> lock(m_);
      done_ = true;
    }
    cv_.notify_all();
    for (auto& th : pool) th.join();
    r_.wall_seconds = wall();
    r_.counters = annealer_.counters();
    r_.iterations = annealer_.counters().iterations;
    r_.candidates.assign(std::make_move_iterator(slots_.begin()), std::make_move_iterator(slots_.end()));
    for (const InteractiveCandidate& c : r_.candidates) r_.form_closed += c.grasp.form_closed;
    mark_first_form_closed();
    r_.approaches = std::move(changes_);
    return std::move(r_);
  }

 private:
  double wall() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  BestList new_best() {
    return BestList(settings_.candidates_per_run,
                    [this](const Eigen::VectorXd& x, const Eigen::VectorXd& y) { return problem_.distinct(x, y); });
  }

  // A worker: closes queued pre-grasps until the replay is done and the queue empty.
  void work() {
    for (;;) {
      Job job;
      {
        std::unique_lock<std::mutex> lock(m_);
        cv_.wait(lock, [&] { return done_ || !queue_.empty(); });
        if (queue_.empty()) return;
        // The newest approach's pre-grasps first, in queue order: a backlog
        // from an approach the operator has left must not delay the answer
        // for the current one. Only the order of the closings changes, not
        // which are closed, so the result stays deterministic.
        auto it = queue_.begin();
        while (it->approach != queue_.back().approach) ++it;
        job = std::move(*it);
        queue_.erase(it);
      }
      PlannedGrasp g = close_pregrasp(model_, hand_, problem_.object_collision(), job.hand_in_object, job.posture, closing_);
      const double t = wall();
      std::lock_guard<std::mutex> lock(m_);
      InteractiveCandidate& c = slots_[job.index];
      g.rank = c.grasp.rank;
      g.state = c.grasp.state;
      g.amplitudes = c.grasp.amplitudes;
      g.quality = c.grasp.quality;
      g.grasp.id = c.grasp.grasp.id;
      g.grasp.object = object_name_;
      c.grasp = std::move(g);
      c.closed_wall = t;
    }
  }

  // Stream sample i in force: its wrist and eigengrasp targets.
  void apply(std::size_t i) {
    problem_.set_wrist(stream_.samples[i].wrist);
    for (int e = 0; e < k_; ++e) {
      const auto& target = stream_.samples[i].amplitudes[static_cast<std::size_t>(e)];
      if (target) annealer_.set_target(np_ + e, *target);
      else annealer_.clear_target(np_ + e);
    }
  }

  // The run's best queued for closing (each palm pose and posture once: a
  // run often ends on the state the previous one ended on, and closing it
  // again would only repeat a result), and a new run begun.
  void flush(long iteration) {
    std::lock_guard<std::mutex> lock(m_);
    int rank = 0;
    for (const BestState& b : run_best_.states()) {
      const Eigen::Isometry3d palm = problem_.hand_in_object(b.x);
      const Eigen::VectorXd q = problem_.posture(b.x);
      if (std::any_of(queued_.begin(), queued_.end(), [&](const auto& e) { return e.first == palm.matrix() && e.second == q; })) {
        ++r_.repeats;
        continue;
      }
      queued_.emplace_back(palm.matrix(), q);
      InteractiveCandidate c;
      c.run = run_;
      c.iteration = iteration;
      c.stream_time = static_cast<double>(iteration) / settings_.iterations_per_second;
      c.sample = static_cast<int>(sample_);
      c.queued_wall = wall();
      c.grasp.rank = rank;
      c.grasp.state = b.x;
      c.grasp.amplitudes = b.x.tail(k_);
      c.grasp.quality = -b.energy;
      c.grasp.grasp.id = object_name_ + "-interactive-r" + std::to_string(run_) + "-" + std::to_string(rank++);
      queue_.push_back(Job{slots_.size(), changes_.size(), palm, q});
      slots_.push_back(std::move(c));
    }
    cv_.notify_all();
    run_best_ = new_best();
    ++run_;
  }

  // The annealing over the stream: the sample in force follows the stream
  // time; a moved wrist ends the run, and so does every restart_every-th
  // iteration.
  void anneal() {
    Annealer& a = annealer_;
    if (!a.start()) return;
    run_best_.offer(a.current(), a.current_energy(), 0);
    long in_run = 0;
    for (long it = 1; it <= ps_.annealing.iterations; ++it) {
      // The sample in force at this iteration's stream time.
      const double now = static_cast<double>(it) / settings_.iterations_per_second;
      std::size_t next = sample_;
      while (next + 1 < stream_.samples.size() && stream_.samples[next + 1].time <= now) ++next;
      if (next != sample_) {
        const bool moved = !same_pose(stream_.samples[next].wrist, stream_.samples[sample_].wrist);
        if (moved && in_run > 0) {  // the run's states are poses from the old wrist: queue them, start afresh
          flush(it - 1);
          a.restart();
          in_run = 0;
        }
        sample_ = next;
        apply(sample_);
        if (moved)
          changes_.push_back({static_cast<int>(sample_), it - 1, static_cast<double>(it - 1) / settings_.iterations_per_second,
                              wall(), -1});
      }
      const bool more = a.step();  // false after the last iteration (done all the same)
      ++in_run;
      run_best_.offer(a.current(), a.current_energy(), it);
      if (in_run == restart_ || !more || it == ps_.annealing.iterations) {
        flush(it);
        a.restart();
        in_run = 0;
      }
      if (!more) break;
    }
  }

  // Each approach's first form-closed candidate queued under it.
  void mark_first_form_closed() {
    for (std::size_t i = 0; i < changes_.size(); ++i) {
      const int until = i + 1 < changes_.size() ? changes_[i + 1].sample : static_cast<int>(stream_.samples.size());
      for (std::size_t c = 0; c < r_.candidates.size() && changes_[i].first_form_closed < 0; ++c)
        if (r_.candidates[c].grasp.form_closed && r_.candidates[c].sample >= changes_[i].sample &&
            r_.candidates[c].sample < until)
          changes_[i].first_form_closed = static_cast<int>(c);
    }
  }

  const model::HandModel& model_;
  const sim::HandGeometry& hand_;
  const std::string& object_name_;
  const OperatorStream& stream_;
  const InteractiveSettings& settings_;
  const sim::ClosingSettings& closing_;
  const PlannerSettings ps_;
  const long restart_;
  EigengraspProblem problem_;
  const int np_, k_;
  const std::chrono::steady_clock::time_point t0_;
  Annealer annealer_;
  InteractiveResult r_;
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<Job> queue_;
  bool done_ = false;
  // r_.candidates only grows under the mutex; a worker fills its own slot.
  std::deque<InteractiveCandidate> slots_;  // stable addresses while it grows
  std::vector<InteractiveResult::Approach> changes_ = std::vector<InteractiveResult::Approach>(1);  // samples that moved the wrist (and the first)
  BestList run_best_;
  int run_ = 0;
  std::size_t sample_ = 0;
  std::vector<std::pair<Eigen::Matrix4d, Eigen::VectorXd>> queued_;  // palm poses and postures queued so far
};

}  // namespace

InteractiveResult plan_interactive(const model::HandModel& model, const EigengraspFile& eigengrasps,
                                   const sim::HandGeometry& hand, const geometry::Mesh& object,
                                   const std::string& object_name, const OperatorStream& stream,
                                   const InteractiveSettings& settings, const sim::ClosingSettings& closing, int threads) {
  check_settings(stream, settings);
  Replay replay(model, eigengrasps, hand, object, object_name, stream, settings, closing);
  return replay.run(std::max(threads, 1));
}

}  // namespace eigenhand::planner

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

InteractiveResult plan_interactive(const model::HandModel& model, const EigengraspFile& eigengrasps,
                                   const sim::HandGeometry& hand, const geometry::Mesh& object,
                                   const std::string& object_name, const OperatorStream& stream,
                                   const InteractiveSettings& settings, const sim::ClosingSettings& closing, int threads) {
  if (stream.samples.empty()) throw std::invalid_argument("plan_interactive: the stream has no samples");
  if (!(settings.iterations_per_second > 0) || !std::isfinite(settings.iterations_per_second))
    throw std::invalid_argument("plan_interactive: iterations_per_second must be positive");
  if (settings.candidates_per_run < 1) throw std::invalid_argument("plan_interactive: candidates_per_run must be >= 1");
  if (!settings.planner.cone) throw std::invalid_argument("plan_interactive: the planner settings need a cone search");
  if (settings.planner.annealing.restart_every < 1)
    throw std::invalid_argument("plan_interactive: restart_every must be >= 1 (the runs whose best are queued)");
  threads = std::max(threads, 1);
  const double duration = settings.duration >= 0 ? settings.duration : stream.samples.back().time + 2.0;
  PlannerSettings ps = settings.planner;
  ps.annealing.iterations = std::max(1L, static_cast<long>(std::ceil(duration * settings.iterations_per_second)));
  const long restart = ps.annealing.restart_every;
  ps.annealing.restart_every = 0;  // restarted here, with each run's best queued (and when the wrist moves)
  EigengraspProblem problem(model, eigengrasps, hand, object, ps);
  problem.set_wrist(stream.samples.front().wrist);
  const int np = problem.pose_variables();
  const int k = eigengrasps.space.size();

  InteractiveResult r;
  std::mutex m;
  std::condition_variable cv;
  std::deque<Job> queue;
  bool done = false;
  const auto t0 = std::chrono::steady_clock::now();
  const auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  // r.candidates only grows under the mutex; a worker fills its own slot.
  std::deque<InteractiveCandidate> slots;  // stable addresses while it grows
  auto worker = [&] {
    for (;;) {
      Job job;
      {
        std::unique_lock<std::mutex> lock(m);
        cv.wait(lock, [&] { return done || !queue.empty(); });
        if (queue.empty()) return;
        // The newest approach's pre-grasps first, in queue order: a backlog
        // from an approach the operator has left must not delay the answer
        // for the current one. Only the order of the closings changes, not
        // which are closed, so the result stays deterministic.
        auto it = queue.begin();
        while (it->approach != queue.back().approach) ++it;
        job = std::move(*it);
        queue.erase(it);
      }
      PlannedGrasp g = close_pregrasp(model, hand, problem.object_collision(), job.hand_in_object, job.posture, closing);
      const double t = wall();
      std::lock_guard<std::mutex> lock(m);
      InteractiveCandidate& c = slots[job.index];
      g.rank = c.grasp.rank;
      g.state = c.grasp.state;
      g.amplitudes = c.grasp.amplitudes;
      g.quality = c.grasp.quality;
      g.grasp.id = c.grasp.grasp.id;
      g.grasp.object = object_name;
      c.grasp = std::move(g);
      c.closed_wall = t;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);

  Annealer a(problem.annealing_problem(), ps.annealing);
  std::size_t sample = 0;
  auto apply = [&](std::size_t i) {
    problem.set_wrist(stream.samples[i].wrist);
    for (int e = 0; e < k; ++e) {
      const auto& target = stream.samples[i].amplitudes[static_cast<std::size_t>(e)];
      if (target) a.set_target(np + e, *target);
      else a.clear_target(np + e);
    }
  };
  apply(0);
  std::vector<InteractiveResult::Approach> changes(1);  // samples that moved the wrist (and the first)
  BestList run_best(settings.candidates_per_run,
                    [&](const Eigen::VectorXd& x, const Eigen::VectorXd& y) { return problem.distinct(x, y); });
  int run = 0;
  // Palm poses and postures queued so far: a run often ends on the state the
  // previous one ended on (a restart from a good grasp rarely finds a legal
  // way out of it), and closing it again would only repeat a result.
  std::vector<std::pair<Eigen::Matrix4d, Eigen::VectorXd>> queued;
  auto flush = [&](long iteration) {
    std::lock_guard<std::mutex> lock(m);
    int rank = 0;
    for (const BestState& b : run_best.states()) {
      const Eigen::Isometry3d palm = problem.hand_in_object(b.x);
      const Eigen::VectorXd q = problem.posture(b.x);
      if (std::any_of(queued.begin(), queued.end(), [&](const auto& e) { return e.first == palm.matrix() && e.second == q; })) {
        ++r.repeats;
        continue;
      }
      queued.emplace_back(palm.matrix(), q);
      InteractiveCandidate c;
      c.run = run;
      c.iteration = iteration;
      c.stream_time = static_cast<double>(iteration) / settings.iterations_per_second;
      c.sample = static_cast<int>(sample);
      c.queued_wall = wall();
      c.grasp.rank = rank;
      c.grasp.state = b.x;
      c.grasp.amplitudes = b.x.tail(k);
      c.grasp.quality = -b.energy;
      c.grasp.grasp.id = object_name + "-interactive-r" + std::to_string(run) + "-" + std::to_string(rank++);
      queue.push_back(Job{slots.size(), changes.size(), palm, q});
      slots.push_back(std::move(c));
    }
    cv.notify_all();
    run_best = BestList(settings.candidates_per_run,
                        [&](const Eigen::VectorXd& x, const Eigen::VectorXd& y) { return problem.distinct(x, y); });
    ++run;
  };
  if (a.start()) {
    run_best.offer(a.current(), a.current_energy(), 0);
    long in_run = 0;
    for (long it = 1; it <= ps.annealing.iterations; ++it) {
      // The sample in force at this iteration's stream time.
      const double now = static_cast<double>(it) / settings.iterations_per_second;
      std::size_t next = sample;
      while (next + 1 < stream.samples.size() && stream.samples[next + 1].time <= now) ++next;
      if (next != sample) {
        const bool moved = !same_pose(stream.samples[next].wrist, stream.samples[sample].wrist);
        if (moved && in_run > 0) {  // the run's states are poses from the old wrist: queue them, start afresh
          flush(it - 1);
          a.restart();
          in_run = 0;
        }
        sample = next;
        apply(sample);
        if (moved) changes.push_back({static_cast<int>(sample), it - 1, static_cast<double>(it - 1) / settings.iterations_per_second, wall(), -1});
      }
      const bool more = a.step();  // false after the last iteration (done all the same)
      ++in_run;
      run_best.offer(a.current(), a.current_energy(), it);
      if (in_run == restart || !more || it == ps.annealing.iterations) {
        flush(it);
        a.restart();
        in_run = 0;
      }
      if (!more) break;
    }
  }
  {
    std::lock_guard<std::mutex> lock(m);
    done = true;
  }
  cv.notify_all();
  for (auto& th : pool) th.join();
  r.wall_seconds = wall();
  r.counters = a.counters();
  r.iterations = a.counters().iterations;
  r.candidates.assign(std::make_move_iterator(slots.begin()), std::make_move_iterator(slots.end()));
  for (const InteractiveCandidate& c : r.candidates) r.form_closed += c.grasp.form_closed;
  for (std::size_t i = 0; i < changes.size(); ++i) {
    const int until = i + 1 < changes.size() ? changes[i + 1].sample : static_cast<int>(stream.samples.size());
    for (std::size_t c = 0; c < r.candidates.size() && changes[i].first_form_closed < 0; ++c)
      if (r.candidates[c].grasp.form_closed && r.candidates[c].sample >= changes[i].sample && r.candidates[c].sample < until)
        changes[i].first_form_closed = static_cast<int>(c);
  }
  r.approaches = std::move(changes);
  return r;
}

}  // namespace eigenhand::planner

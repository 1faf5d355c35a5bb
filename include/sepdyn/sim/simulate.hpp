#pragma once
/// \file
/// The simulation loop: integrate, sample at a fixed output interval, record every sample.

#include <atomic>
#include <functional>
#include <limits>
#include <string>

#include "sepdyn/sim/integrator.hpp"
#include "sepdyn/sim/mode_switching.hpp"
#include "sepdyn/sim/state_history.hpp"
#include "sepdyn/sim/trajectory.hpp"

namespace sepdyn {

/// Ends a run at the first sample where a recorded column leaves a range: the centre of mass
/// below the platform (the body has left its edge), a fall, a speed limit. Checked at every
/// output sample, so the stop time is known to the output interval.
struct StopCondition {
  std::string column;  ///< a column of the run's time series (make_trajectory)
  double below = -std::numeric_limits<double>::infinity();  ///< stop when the value is below
  double above = std::numeric_limits<double>::infinity();   ///< or above this
};

/// Settings of a run.
struct SimulationOptions {
  double start_time = 0.0;        ///< s
  double end_time = 10.0;         ///< s
  double output_interval = 0.01;  ///< s between recorded samples
  /// End the run at the first contact event: a sample is recorded there and the event's
  /// trigger (to = from: the new modes are not resolved) goes into the events; the run counts
  /// as completed. E.g. to classify a perturbed start as a fall at its first lift-off.
  bool stop_at_first_event = false;
  /// Mode switches allowed at one instant (within 1e-10 s) before the run stops as chattering.
  int max_switches_at_one_instant = 20;
  /// Samples a run may record (0: no limit): every sample stays in memory, so a run of
  /// 10^7 samples would take gigabytes. `sepdyn run --allow-large` lifts it.
  double max_samples = 1e6;
  /// The run ends, completed, at the first sample that meets one of these.
  std::vector<StopCondition> stop_when;
  /// Delayed feedback: the past before the start of the coordinates given one (the others
  /// hold their initial values); used only when the controller has delays.
  std::vector<HistoryFunction> initial_history;
  /// When set and true (a signal handler's flag), the run ends within the integrator's next
  /// step, not completed, with SimulationResult::interrupted; what was recorded is kept.
  const std::atomic<bool>* interrupt = nullptr;
  /// Called after each recorded sample with the trajectory (its last row is the new one), e.g.
  /// to stream it to disk (CsvStream); may be empty.
  std::function<void(const Trajectory&)> on_sample;
  /// The columns the run must compute (empty: all). The costlier groups of columns none of
  /// which is named (SampleGroups) are left out of every sample and hold NaN. A sweep's runs
  /// name what their rows read.
  std::vector<std::string> columns;
  IntegratorOptions integrator;
};

/// What a run produced. A failed run keeps every sample recorded before the failure.
struct SimulationResult {
  Trajectory trajectory;
  IntegratorStats stats;
  double wall_time = 0.0;  ///< s
  bool completed = false;
  std::string error;                 ///< why the run stopped early (empty if completed)
  std::vector<ContactEvent> events;  ///< every contact event, in time order
  double failed_at = 0.0;            ///< simulated time of the failure, s
  bool stopped_at_event = false;     ///< ended early by SimulationOptions::stop_at_first_event
  /// Which SimulationOptions::stop_when ended the run, and with what value ("com_y = -0.52 <
  /// -0.5"); empty if none did.
  std::string stopped_by;
  bool interrupted = false;  ///< ended by SimulationOptions::interrupt
};

/// Called after each sample with (t, end_time); may be empty.
using ProgressFn = std::function<void(double, double)>;

/// Columns recorded for a system: time; every coordinate (its name) and rate (name + "d");
/// every actuator input; `<contact>.shear`, `<contact>.normal` (force of the base on the body
/// in the contact frame, N); com_x, com_y; cop_x (centre of pressure along the base surface,
/// including the shift by any torque of the base on the body: cop = (sum N_i s_i + tau_ccw) / N);
/// energy (kinetic + potential, inertial frame); spin_momentum (if the base spins);
/// drift_position, drift_velocity (largest constraint violation of the active contacts);
/// `<contact>.mode` (0 stuck, 1 sliding, 2 separated), `<contact>.gap` (normal gap, m) and
/// `<contact>.slip_velocity` (the point's velocity along the surface's tangent, m/s);
/// with a spinning base, `<contact>.lateral` (its share of the out-of-plane load, N),
/// lateral_load (N), lateral_moment_radial and lateral_moment_yaw (N m; contact/out_of_plane.hpp);
/// `base.<coordinate>.drive` (the load its drive supplies, System::drive_load, N or N m) and,
/// for a dynamic coordinate, `base.<coordinate>.reaction` (the body's load on it); with
/// SystemOptions::energy_accounting, work_actuators, work_drive, friction_dissipation,
/// damping_dissipation, impact_losses (J, from the start) and energy_residual (J: E(t) - E(0)
/// less the works plus the dissipation, zero but for the integration error).
Trajectory make_trajectory(const System& system);

/// The prefix of a driven coordinate's columns, `<prefix>.drive` and `<prefix>.reaction`:
/// `base.<name>` for a base coordinate, `<name>` for a driven body coordinate.
std::string drive_column_prefix(const Model& model, const BaseCoordinate& drive);

/// The groups of a sample's columns that cost more than a copy; a group left out holds NaN.
/// Made by sample_groups, which also counts each group's columns (what a left-out group skips).
struct SampleGroups {
  bool balance = true;       ///< `<foot>.cop`, `.cop_margin`, com_along, xcom, margin_of_stability,
                             ///< tipping_ratio, tipping_margin
  bool out_of_plane = true;  ///< `<contact>.lateral`, lateral_load, lateral_moment_*
  bool drives = true;        ///< `<prefix>.drive`, `<prefix>.reaction`
  std::size_t balance_columns = 0, out_of_plane_columns = 0, drive_columns = 0;
};

/// The groups that hold one of `columns` of the system's samples (make_trajectory); every group
/// when `columns` is empty. A name that is no column's is in no group (simulate() refuses it).
SampleGroups sample_groups(const System& system, const std::vector<std::string>& columns);

/// Records one sample of (t, x) into `trajectory`, evaluating the forces. Throws
/// SimulationError if the state is not finite or the evaluation fails.
void record_sample(const System& system,
                   double t,
                   const Eigen::VectorXd& x,
                   Workspace& ws,
                   Trajectory& trajectory,
                   const SampleGroups& groups = {});

/// Records one sample of state x from a workspace already evaluated at (t, x)
/// (System::derivative).
void append_sample(const System& system,
                   double t,
                   const double* x,
                   const Workspace& ws,
                   Trajectory& trajectory,
                   const SampleGroups& groups = {});

/// Throws InputError for options a run would refuse before its first step: times that are not
/// finite or not ordered, an interval that gives more than `max_samples` samples or that is lost
/// in the start time's rounding, more than 1e12 RK4 steps, column names that clash (unless
/// `columns` is false: they depend on the system alone). simulate() calls it; loading a scenario
/// calls it too, so that `sepdyn check` finds the same.
void check_simulation_options(const System& system,
                              const SimulationOptions& options,
                              bool columns = true);

/// Runs from x0 (a System state vector) over [start_time, end_time]. Throws InputError for bad
/// options; a failure during the run ends it and is reported in the result.
SimulationResult simulate(const System& system,
                          const Eigen::VectorXd& x0,
                          const SimulationOptions& options,
                          const ProgressFn& progress = {});

/// Runs one system again and again (a sweep's worker, from one start after another), keeping
/// what simulate() would make for each run: the workspaces, and the integrator while the
/// integrator options stay the same (reset, not made again; ARKODE's, whose reset is not a new
/// one's, is made for each run: Integrator::resets_as_new). Each run gives what a fresh
/// simulate() gives, bit for bit: both workspaces start from the system's blank one (no mode,
/// kept null basis or profile sample carried over), the integrator from its reset, and the
/// counters are the run's own. An integrator whose run failed is made again. The system must
/// outlive the Simulator. Not thread-safe: one per thread.
class Simulator {
 public:
  explicit Simulator(const System& system);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// simulate(system(), x0, options, progress).
  SimulationResult run(const Eigen::VectorXd& x0,
                       const SimulationOptions& options,
                       const ProgressFn& progress = {});
  const System& system() const { return system_; }
  /// How many integrators the runs so far have made (1 while the options stay the same).
  int integrators_made() const { return integrators_made_; }

 private:
  const System& system_;
  Trajectory columns_;  // make_trajectory(system): each run's table starts as a copy
  Workspace blank_;     // make_workspace(), copied over the workspaces at each run's start
  Workspace ws_;        // the samples'
  std::unique_ptr<Integrator> integrator_;
  IntegratorOptions made_with_;  // integrator_'s options (with the delays' step limits)
  int integrators_made_ = 0;
};

}  // namespace sepdyn

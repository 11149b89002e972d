// kernel.hpp: the batched ensemble integrator: many pendulums at once, SIMD across trajectories.
//
// Method. Classical fixed-step RK4, one step size per run, every trajectory in its own SIMD lane
// (the lane width is the widest vector unit the CPU has, chosen at run time by Highway's dynamic
// dispatch: AVX-512, AVX2, SSE4 or scalar). Work is cut into chunks of `steps` steps; for a
// periodic drive one chunk is one drive period, so a chunk boundary is a stroboscopic sample t = kT
// exactly. The coil currents of every lane are i1 = amplitude_1 · drive_1(t) and
// i2 = amplitude_2 · drive_2(t), with the shared waveforms drive_1, drive_2 tabulated at the three
// stage times of each step of a chunk (t_j, t_j + h/2, t_j + h) from the step index, never by
// accumulating t; constant currents are the table of ones. After every chunk the LaneSource sees
// each lane's state and the range of θ over the chunk's step points, and either lets it go on or
// finishes it and loads the next trajectory into that lane. A lane's arithmetic depends only on its
// own trajectory (no reduction across lanes), so results do not depend on which lane, batch, tile
// or thread computed them; they can differ in the last bits between vector units (FMA contraction,
// vector math), so the chosen target is reported with every result. For per-lane drives there is
// also an adaptive method (RunSweptLanesAdaptive below: Dormand–Prince 5(4), a step per lane), and
// for constant currents RunLanesAdaptive.
//
//   KernelCoefficients k = KernelCoefficientsFor(pendulum);
//   ChunkPlan plan = ChunkPlan::Periodic(drive_frequency_hz, phase_rad, 256);
//   RunLanes(k, plan, &my_source);        // my_source implements LaneSource
#pragma once

#include <string>
#include <vector>

#include "core/model/pendulum.hpp"

namespace magpend {

// The model flattened into the numbers the kernel needs (one struct for all three models).
struct KernelCoefficients {
  // 0 charges (model 1), 1 fitted (model 2), 2 rational (model hb, which also has γ(θ − θ³/6) and
  // the linear friction (β + χ Ms) θ̇)
  int law = 0;
  double inv_j = 0, c = 0, gamma = 0, beta = 0, mc = 0, dm = 0, inv_vs2 = 0, chi = 0;
  double linear_friction = 0;  // β + χ Ms
  double alpha = 0, sin_a = 0, cos_a = 0;
  double sigma = 0, one_plus_eps = 0;  // law 0
  double two_a_over_b = 0, inv_b = 0;  // law 1
  double eta = 0, mu2 = 0;             // law 2
  // The same model for the scalar baseline, which evaluates the templates of
  // core/model/equation_of_motion.hpp.
  ModelKind model = ModelKind::kCharges;
  ModelCoefficients<double> coefficients;
};
KernelCoefficients KernelCoefficientsFor(const Pendulum& pendulum);

// The step schedule shared by all lanes of a run.
struct ChunkPlan {
  int steps = 256;              // RK4 steps per chunk, >= 1
  double step_s = 0.0;          // h, s
  std::vector<double> drive_1;  // 3·steps waveform values at (t_j, t_j + h/2, t_j + h)
  std::vector<double> drive_2;
  // One drive period of i1 = A1 sin(ωt), i2 = A2 sin(ωt − φ) in `steps` steps.
  static ChunkPlan Periodic(double frequency_hz, double phase_rad, int steps);
  // Constant currents (amplitudes are the currents): `steps` steps of step_s per chunk.
  static ChunkPlan Constant(double step_s, int steps);
};

// The trajectory a lane integrates.
struct LaneStart {
  double amplitude_1 = 0, amplitude_2 = 0;  // A
  double theta = 0, velocity = 0;           // rad, rad/s
};

// What a run is fed from and reports to; called from the thread that runs RunLanes only.
class LaneSource {
 public:
  virtual ~LaneSource() = default;
  // The next trajectory for `lane`, or false when there is none left (the lane idles).
  virtual bool Load(int lane, LaneStart* start) = 0;
  // After a chunk: the lane's state and min/max θ over the chunk's step points (start included).
  // Returns true when the lane's trajectory is finished (the lane is then loaded again).
  virtual bool AfterChunk(int lane, double theta, double velocity, double theta_min,
                          double theta_max) = 0;
};

// Runs until every lane idles. `lanes` of the source are 0..EnsembleLanes()−1.
void RunLanes(const KernelCoefficients& k, const ChunkPlan& plan, LaneSource* source);
// The same method one trajectory at a time in plain C++ with the standard library's math: the
// scalar baseline of the benchmarks and an independent check of the vector code. Its right-hand
// side is eom::Acceleration, the same as Pendulum::Rhs bit for bit.
void RunLanesScalar(const KernelCoefficients& k, const ChunkPlan& plan, LaneSource* source);

// --- per-lane drives: sweeps ----------------------------------------------------------------
//
// The same RK4 with every lane under its own sinusoidal drive: i1 = A1 sin(ωt), i2 = A2 sin(ωt −
// φ) with the lane's own f, φ and steps per period N (h = 1/(f N)). The drive is evaluated from the
// lane's step index (phase 2π (j + s/2)/N, the same formula as ChunkPlan::Periodic) with the
// kernel's sine, not from a table, so lanes with different frequencies run side by side; each lane
// reports after each of its own periods (t = kT exactly), and the local extrema of θ inside each
// step are located on the step's cubic Hermite interpolant (hermite.hpp) and reported as they
// occur. A lane's arithmetic depends only on its own trajectory, as in RunLanes.
struct SweptLaneStart {
  double amplitude_1 = 0, amplitude_2 = 0;  // A
  double frequency_hz = 1, phase_rad = 0;   // f, φ
  int steps_per_period = 64;                // N >= 1
  double theta = 0, velocity = 0;           // rad, rad/s
};

class SweptLaneSource {
 public:
  virtual ~SweptLaneSource() = default;
  virtual bool Load(int lane, SweptLaneStart* start) = 0;
  // A local maximum (maximum = true) or minimum of θ inside the lane's current period.
  virtual void OnExtremum(int lane, double theta, bool maximum) = 0;
  // After each of the lane's periods: its state and min/max θ over the period's step points.
  // Returns true when the lane's trajectory is finished (the lane is then loaded again).
  virtual bool AfterPeriod(int lane, double theta, double velocity, double theta_min,
                           double theta_max) = 0;
};

void RunSweptLanes(const KernelCoefficients& k, SweptLaneSource* source);
// The scalar baseline of RunSweptLanes (eom::Acceleration, std::sin), one trajectory at a time.
void RunSweptLanesScalar(const KernelCoefficients& k, SweptLaneSource* source);

// The kernels' integration methods: fixed-step RK4 (RunLanes, RunSweptLanes) or the adaptive
// Dormand–Prince 5(4) pair (RunSweptLanesAdaptive, RunLanesAdaptive).
enum class StepMethod { kRk4, kDopri5 };
// "rk4" or "dopri5" (the spec's and result.json's spelling).
const char* StepMethodName(StepMethod method);

// --- per-lane drives, adaptive steps ----------------------------------------------------------
//
// The same sources on the Dormand–Prince 5(4) pair (FSAL: six right-hand sides per step; the
// tableau is in dopri.hpp) with error control per lane: every lane has its own step h. The error
// of a step is the RMS over (θ, θ̇) of |5th − 4th order| / (atol + rtol·max(|y|, |y_new|)); a step
// with error <= 1 is accepted, otherwise it is rejected (masked: the lane keeps its state) and
// retried shorter. The next step is h·clamp(safety·err^−0.17·err_prev^0.04, min_factor,
// max_factor) after an accepted step (Hairer's PI controller, no growth right after a rejection)
// and h·max(min_factor, safety·err^−0.2) after a rejected one, never longer than
// min(max_step_s, T/8). Steps are clipped to the lane's period end, so each stroboscopic time kT
// is a step end exactly (a step that would leave less than a tenth of itself before the period end
// is stretched to it instead, up to 10 % longer than proposed); the time within the period τ is
// kept per lane and reset to 0 at each period end, and the drive phase is 2π τ/T (no
// accumulated t, no table). SweptLaneStart::steps_per_period is not used. Extrema of θ inside each
// accepted step are located on the step's cubic Hermite interpolant, as in RunSweptLanes.
struct StepControl {
  double rtol = 1e-7;          // relative tolerance, > 0
  double atol = 1e-7;          // absolute tolerance (rad and rad/s), > 0
  double max_step_s = 0.02;    // longest step, s (and never above T/8), > 0
  double first_step_s = 1e-3;  // each trajectory's first trial step, s (clipped as above)
  double min_step_s = 1e-10;   // a step this short is accepted whatever its error, s
  double safety = 0.9;         // safety factor of the controller
  double min_factor = 0.2;     // largest shrink per step (h_next >= min_factor·h)
  double max_factor = 5.0;     // largest growth per step (h_next <= max_factor·h)
  bool IsValid(std::string* why) const;
};

// Accepted and rejected steps of an adaptive run, summed over its trajectories.
struct StepCounts {
  double accepted = 0, rejected = 0;
};

void RunSweptLanesAdaptive(const KernelCoefficients& k, const StepControl& control,
                           SweptLaneSource* source, StepCounts* counts = nullptr);
// The scalar baseline of RunSweptLanesAdaptive (eom::Acceleration, std:: math), the same
// controller one trajectory at a time.
void RunSweptLanesAdaptiveScalar(const KernelCoefficients& k, const StepControl& control,
                                 SweptLaneSource* source, StepCounts* counts = nullptr);

// --- constant currents, adaptive steps -------------------------------------------------------
//
// RunLanes' sources under constant currents (i1 = amplitude_1, i2 = amplitude_2) on the adaptive
// pair and controller of RunSweptLanesAdaptive, a step per lane. The source sees each lane after
// every interval_s of its time (a step end exactly, as a period end above) with min/max θ over the
// interval's step points. With no drive to resolve, the longest step is control.max_step_s alone.
void RunLanesAdaptive(const KernelCoefficients& k, const StepControl& control, double interval_s,
                      LaneSource* source, StepCounts* counts = nullptr);
// Its scalar baseline (eom::Acceleration), one trajectory at a time.
void RunLanesAdaptiveScalar(const KernelCoefficients& k, const StepControl& control,
                            double interval_s, LaneSource* source, StepCounts* counts = nullptr);

// θ̈ of the vector kernel's right-hand side, as RunLanes evaluates it on the dispatched target, at
// n states (θ, θ̇) with coil currents (i1, i2): out[j] for state j. For the tests that hold the
// vector form to eom::Acceleration.
void KernelAccelerations(const KernelCoefficients& k, std::size_t n, const double* theta,
                         const double* velocity, const double* i1, const double* i2, double* out);

// Lanes of RunLanes on this CPU (doubles per vector of the dispatched target), and the target's
// name ("AVX3", "AVX2", "SSE4", "EMU128", …).
int EnsembleLanes();
std::string EnsembleTarget();
// The targets compiled in and supported here, best first (for benchmarks and reports).
std::vector<std::string> EnsembleTargets();
// Restricts dispatch to the named target (as EnsembleTargets() spells it) for benchmarks; "" undoes
// it. Returns false for an unknown or unsupported name.
bool ForceEnsembleTarget(const std::string& name);

}  // namespace magpend

#include "model/pendulum.hpp"

#include <cmath>
#include <stdexcept>

namespace magpend {

const char* ModelName(ModelKind kind) {
  switch (kind) {
    case ModelKind::kCharges:
      return "1";
    case ModelKind::kFitted:
      return "2";
    case ModelKind::kApproximate:
      return "hb";
  }
  return "?";
}

bool ParseModel(const std::string& name, ModelKind* out) {
  if (name == "1")
    *out = ModelKind::kCharges;
  else if (name == "2")
    *out = ModelKind::kFitted;
  else if (name == "hb")
    *out = ModelKind::kApproximate;
  else
    return false;
  return true;
}

bool ModelNeedsSigma(ModelKind kind) { return kind != ModelKind::kFitted; }

Pendulum::Pendulum(ModelKind kind, const PendulumParameters& params,
                   std::shared_ptr<const Drive> drive)
    : kind_(kind), params_(params), drive_(std::move(drive)) {
  std::string why;
  if (!params_.IsValid(&why)) throw std::invalid_argument("invalid parameters: " + why);
  if (!drive_) throw std::invalid_argument("Pendulum needs a drive");
  if (ModelNeedsSigma(kind) && !params_.HasSigma())
    throw std::invalid_argument(std::string("model ") + ModelName(kind) +
                                " needs sigma_nm_per_a (set it or run the sigma fit)");
  linear_friction_ = params_.beta_nm_s_per_rad + params_.chi_s_per_rad * params_.ms_nm;
  switch (kind) {
    case ModelKind::kCharges:
      law_ = std::make_unique<ChargesLaw>(params_.sigma_nm_per_a, params_.Epsilon());
      break;
    case ModelKind::kFitted:
      law_ = std::make_unique<FittedLaw>(params_.a_nm_rad_per_a, params_.b_rad2);
      break;
    case ModelKind::kApproximate: {
      const auto rc = ApproximateModelCoefficients(params_.sigma_nm_per_a, params_.Epsilon(),
                                                   params_.eta_reading);
      law_ = std::make_unique<RationalLaw>(rc.eta, rc.mu_rad);
      break;
    }
  }
}

double Pendulum::MagneticTorque(double theta, Currents c) const {
  const double a = params_.alpha_rad;
  return c.i1_a * law_->Torque(theta - a) + c.i2_a * law_->Torque(theta + a);
}

double Pendulum::MagneticTorqueSlope(double theta, Currents c) const {
  const double a = params_.alpha_rad;
  return c.i1_a * law_->TorqueSlope(theta - a) + c.i2_a * law_->TorqueSlope(theta + a);
}

double Pendulum::RestoringTorque(double theta) const {
  const double g =
      kind_ == ModelKind::kApproximate ? theta - theta * theta * theta / 6.0 : std::sin(theta);
  return params_.c_nm_per_rad * theta + params_.gamma_nm * g;
}

double Pendulum::RestoringSlope(double theta) const {
  const double g = kind_ == ModelKind::kApproximate ? 1.0 - 0.5 * theta * theta : std::cos(theta);
  return params_.c_nm_per_rad + params_.gamma_nm * g;
}

double Pendulum::FrictionTorque(double v) const {
  if (kind_ == ModelKind::kApproximate) return linear_friction_ * v;
  const auto& q = params_;
  const double e = std::exp(-v * v / (q.vs_rad_per_s * q.vs_rad_per_s));
  return q.beta_nm_s_per_rad * v +
         (q.mc_nm + (q.ms_nm - q.mc_nm) * e) * std::tanh(q.chi_s_per_rad * v);
}

double Pendulum::FrictionSlope(double v) const {
  if (kind_ == ModelKind::kApproximate) return linear_friction_;
  const auto& q = params_;
  const double vs2 = q.vs_rad_per_s * q.vs_rad_per_s;
  const double e = std::exp(-v * v / vs2);
  const double th = std::tanh(q.chi_s_per_rad * v);
  const double level = q.mc_nm + (q.ms_nm - q.mc_nm) * e;
  const double dlevel = (q.ms_nm - q.mc_nm) * e * (-2.0 * v / vs2);
  return q.beta_nm_s_per_rad + dlevel * th + level * q.chi_s_per_rad * (1.0 - th * th);
}

double Pendulum::StaticTorque(double theta, Currents c) const {
  return MagneticTorque(theta, c) - RestoringTorque(theta);
}

double Pendulum::StaticTorqueSlope(double theta, Currents c) const {
  return MagneticTorqueSlope(theta, c) - RestoringSlope(theta);
}

double Pendulum::Potential(double theta, Currents c) const {
  const double a = params_.alpha_rad;
  const double magnetic = c.i1_a * law_->Potential(theta - a) + c.i2_a * law_->Potential(theta + a);
  const double th2 = theta * theta;
  const double gravity = kind_ == ModelKind::kApproximate
                             ? params_.gamma_nm * (0.5 * th2 - th2 * th2 / 24.0)
                             : -params_.gamma_nm * std::cos(theta);
  return magnetic + 0.5 * params_.c_nm_per_rad * th2 + gravity;
}

double Pendulum::Energy(double theta, double v, Currents c) const {
  return 0.5 * params_.j_kg_m2 * v * v + Potential(theta, c);
}

void Pendulum::Rhs(double t, const double* y, double* dydt) const {
  const Currents c = drive_->At(t);
  dydt[0] = y[1];
  dydt[1] = (StaticTorque(y[0], c) - FrictionTorque(y[1])) / params_.j_kg_m2;
}

Eigen::Matrix2d Pendulum::Linearization(double theta, double v, Currents c) const {
  Eigen::Matrix2d m;
  m << 0.0, 1.0, StaticTorqueSlope(theta, c) / params_.j_kg_m2, -FrictionSlope(v) / params_.j_kg_m2;
  return m;
}

void Pendulum::Jacobian(double t, const double* y, double* jac) const {
  const Eigen::Matrix2d m = Linearization(y[0], y[1], drive_->At(t));
  jac[0] = m(0, 0);
  jac[1] = m(0, 1);
  jac[2] = m(1, 0);
  jac[3] = m(1, 1);
}

}  // namespace magpend

#include "core/model/pendulum.hpp"

#include <cmath>
#include <stdexcept>

namespace magpend {

ModelCoefficients<double> ModelCoefficientsFor(ModelKind kind, const PendulumParameters& p) {
  ModelCoefficients<double> m;
  m.j = p.j_kg_m2;
  m.beta = p.beta_nm_s_per_rad;
  m.c = p.c_nm_per_rad;
  m.gamma = p.gamma_nm;
  m.mc = p.mc_nm;
  m.ms = p.ms_nm;
  m.vs = p.vs_rad_per_s;
  m.chi = p.chi_s_per_rad;
  m.alpha_1 = p.alpha_rad;
  m.alpha_2 = p.alpha_rad;
  m.sigma = p.sigma_nm_per_a;
  m.epsilon = p.Epsilon();
  m.a = p.a_nm_rad_per_a;
  m.b = p.b_rad2;
  if (kind == ModelKind::kApproximate) {
    const auto rc = ApproximateModelCoefficients(m.sigma, m.epsilon, p.eta_reading);
    m.eta = rc.eta;
    m.mu = rc.mu_rad;
  }
  return m;
}

Pendulum::Pendulum(ModelKind kind, const PendulumParameters& params,
                   std::shared_ptr<const Drive> drive)
    : kind_(kind), params_(params), drive_(std::move(drive)) {
  std::string why;
  if (!params_.IsValid(&why)) throw std::invalid_argument("invalid parameters: " + why);
  if (!drive_) throw std::invalid_argument("Pendulum needs a drive");
  if (ModelNeedsSigma(kind) && !params_.HasSigma())
    throw std::invalid_argument(std::string("model ") + ModelName(kind) +
                                " needs sigma_nm_per_a (set it or run the sigma fit)");
  coefficients_ = ModelCoefficientsFor(kind, params_);
  linear_friction_ = eom::LinearFrictionCoefficient(coefficients_);
  const ModelCoefficients<double>& m = coefficients_;
  switch (kind) {
    case ModelKind::kCharges:
      law_ = std::make_unique<ChargesLaw>(m.sigma, m.epsilon);
      break;
    case ModelKind::kFitted:
      law_ = std::make_unique<FittedLaw>(m.a, m.b);
      break;
    case ModelKind::kApproximate:
      law_ = std::make_unique<RationalLaw>(m.eta, m.mu);
      break;
  }
}

double Pendulum::MagneticTorque(double theta, Currents c) const {
  return eom::MagneticTorque(kind_, coefficients_, theta, c.i1_a, c.i2_a);
}

double Pendulum::MagneticTorqueSlope(double theta, Currents c) const {
  const double a = params_.alpha_rad;
  return c.i1_a * law_->TorqueSlope(theta - a) + c.i2_a * law_->TorqueSlope(theta + a);
}

double Pendulum::RestoringTorque(double theta) const {
  return eom::RestoringTorque(kind_, coefficients_, theta);
}

double Pendulum::RestoringSlope(double theta) const {
  const double g = kind_ == ModelKind::kApproximate ? 1.0 - 0.5 * theta * theta : std::cos(theta);
  return params_.c_nm_per_rad + params_.gamma_nm * g;
}

double Pendulum::FrictionTorque(double v) const {
  return eom::FrictionTorque(kind_, coefficients_, v);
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
  dydt[1] = eom::Acceleration(kind_, coefficients_, y[0], y[1], c.i1_a, c.i2_a);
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

// integrator_options.cpp: the integrator's method names and options' checks.
// Apart from the computation so that the spec side links it without the solvers.
#include "core/solve/integrator.hpp"

#include "core/io/format.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace magpend {

bool ParseMethod(const std::string& name, Method* out) {
  for (Method m : {Method::kCvodeAdams, Method::kCvodeBdf, Method::kArkodeErk}) {
    if (name == MethodName(m)) {
      *out = m;
      return true;
    }
  }
  return false;
}

bool IntegratorOptions::IsValid(std::string* why) const {
  std::string reason;
  // Written as !(in range) so that NaN fails every test.
  if (!(rtol > 0.0 && rtol <= 1e-2)) {
    reason = "rtol = " + FormatNumber(rtol, 10) + " must be in (0, 1e-2]";
  } else if (!(atol > 0.0 && std::isfinite(atol))) {
    reason = "atol = " + FormatNumber(atol, 10) + " must be finite and > 0";
  } else if (max_steps < 1) {
    reason = "max_steps = " + std::to_string(max_steps) + " must be >= 1";
  } else if (!(max_step >= 0.0 && std::isfinite(max_step))) {
    reason = "max_step = " + FormatNumber(max_step, 10) + " must be finite and >= 0 (0 = no limit)";
  } else if (erk_order < 2 || erk_order > 8) {
    reason = "erk_order = " + std::to_string(erk_order) + " must be in 2..8";
  } else if (erk_order == 7) {
    // ERKStepSetOrder only selects among ARKODE's default tables; 6.4 has none of order 7 and
    // quietly runs the order-8 table instead, which would misreport the method used.
    reason =
        "erk_order = 7 is not available: ARKODE 6.4 has default explicit tables of order 2, "
        "3, 4, 5, 6 and 8 only (ERKStepSetOrder(7) would silently use order 8)";
  }
  if (reason.empty()) return true;
  if (why != nullptr) *why = std::move(reason);
  return false;
}

const char* MethodName(Method m) {
  switch (m) {
    case Method::kCvodeAdams:
      return "cvode-adams";
    case Method::kCvodeBdf:
      return "cvode-bdf";
    case Method::kArkodeErk:
      return "arkode-erk";
  }
  return "unknown";
}

}  // namespace magpend

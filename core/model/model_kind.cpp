// model_kind.cpp: the models' names.
// Apart from the computation so that the spec side links it without the solvers.
#include "core/model/pendulum.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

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

}  // namespace magpend

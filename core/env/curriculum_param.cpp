#include "core/env/curriculum_param.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/base/input_error.h"

namespace dojo::core {

double curriculumValue(const CurriculumParam& param, double level) {
  // Linear between the ends, then the rounding rule.
  const double lambda = std::clamp(level, 0.0, 1.0);
  const double value = param.atZero + lambda * (param.atOne - param.atZero);
  switch (param.rounding) {
    case CurriculumRounding::None:
      return value;
    case CurriculumRounding::HalfEven: {
      // Ties go to the even neighbour, as Python's round() does.
      const double floor = std::floor(value);
      const double fraction = value - floor;
      if (fraction > 0.5) return floor + 1.0;
      if (fraction < 0.5) return floor;
      return std::fmod(floor, 2.0) == 0.0 ? floor : floor + 1.0;
    }
    case CurriculumRounding::HalfAwayZero:
      return std::round(value);
  }
  return value;
}

ParamSet sceneParamsAtLevel(const ParamSet& base, const std::vector<CurriculumParam>& params, double level) {
  // Each declared key gets its value in the spec's type; ParamSet::set checks the range.
  ParamSet out = base;
  for (const CurriculumParam& param : params) {
    const ParamSpec* spec = out.spec(param.key);
    const InputLocation where{"", 0, 0, "scene." + param.key};
    if (!spec) throw InputError(where, "curriculum parameter is not a parameter of the scene");
    const double value = curriculumValue(param, level);
    if (spec->type == ParamType::Int)
      out.set(param.key, static_cast<long long>(value), where);
    else
      out.set(param.key, value, where);
  }
  return out;
}

void checkCurriculumDeclaration(const std::string& sceneId, const std::vector<CurriculumParam>& params,
                                const ParamSet& sceneParams) {
  // Every key once, a parameter that may change between episodes, integer-valued when the type says so.
  std::vector<std::string> seen;
  for (const CurriculumParam& param : params) {
    const std::string what = "scene '" + sceneId + "' curriculum parameter '" + param.key + "'";
    const ParamSpec* spec = sceneParams.spec(param.key);
    if (!spec) throw std::logic_error(what + " is not a parameter of the scene");
    if (std::find(seen.begin(), seen.end(), param.key) != seen.end())
      throw std::logic_error(what + " is declared twice");
    seen.push_back(param.key);
    if (spec->when == ApplyWhen::Restart)
      throw std::logic_error(what + " is a Restart parameter; curriculum parameters must apply at the next episode");
    if (spec->type != ParamType::Int && spec->type != ParamType::Float)
      throw std::logic_error(what + " is not a number");
    if (spec->type == ParamType::Int && param.rounding == CurriculumRounding::None)
      throw std::logic_error(what + " is an integer parameter and needs a rounding rule");
    for (const double end : {curriculumValue(param, 0.0), curriculumValue(param, 1.0)})
      if (end < spec->min || end > spec->max)
        throw std::logic_error(what + " leaves the parameter's range at one end of the curriculum");
  }
}

}  // namespace dojo::core

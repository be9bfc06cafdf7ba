#include "harness/formats/json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace hallway::harness {
namespace {

// A copy with every floating-point number rounded to 9 significant digits; integral ones within
// 2^53 become integers, so they print without a ".0".
Json rounded(const Json& j) {
  switch (j.type()) {
    case Json::value_t::number_float: {
      const double v = j.get<double>();
      if (!std::isfinite(v)) return nullptr;
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.9g", v);
      const double r = std::strtod(buf, nullptr);
      if (r == std::floor(r) && std::fabs(r) < 9007199254740992.0) return static_cast<std::int64_t>(r);
      return r;
    }
    case Json::value_t::object: {
      Json out = Json::object();
      for (const auto& [k, v] : j.items()) out[k] = rounded(v);
      return out;
    }
    case Json::value_t::array: {
      Json out = Json::array();
      for (const auto& v : j) out.push_back(rounded(v));
      return out;
    }
    default:
      return j;
  }
}

}  // namespace

std::string dump_json(const Json& j) { return rounded(j).dump(2, ' ', false, Json::error_handler_t::replace) + "\n"; }

}  // namespace hallway::harness

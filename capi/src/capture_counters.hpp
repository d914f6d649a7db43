// Named decoder counters into a caller's sextant_counter array (capture and live handles).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "checks.hpp"
#include "sextant.h"
#include "sextant/drivers/capture_source.hpp"

namespace sextant::capi {

/// *count = all.size(); copies them unless it is a size query (capacity 0, out NULL). Too small
/// an array gives kInvalidArgument naming `function`, with *count set and `out` untouched.
inline Status CopyCounters(const std::vector<drivers::CaptureCounter>& all, const char* function,
                           sextant_counter* out, std::size_t capacity, std::size_t* count) {
  *count = all.size();
  if (capacity == 0 && out == nullptr) return Status::Ok();
  if (Status s = NotNull(out, function, "counters"); !s.ok()) return s;
  if (capacity < all.size()) {
    return Status(StatusCode::kInvalidArgument, std::string(function) + ": capacity " + std::to_string(capacity) +
                                                    " is below the " + std::to_string(all.size()) + " counters");
  }
  for (std::size_t i = 0; i < all.size(); ++i) out[i] = sextant_counter{all[i].name, all[i].count};
  return Status::Ok();
}

}  // namespace sextant::capi

// sextant_live_options -> LivePipelineOptions: the endpoint strings parsed, defaults filled in.
#pragma once

#include "sextant.h"
#include "sextant/drivers/live_pipeline.hpp"
#include "sextant/status.hpp"

namespace sextant::capi {

/// The pipeline's options from the caller's struct (NULL = defaults); kInvalidArgument names the
/// bad field and entry. `logger` goes to the pipeline.
Status LiveOptionsFrom(const sextant_live_options* c, Logger logger, drivers::LivePipelineOptions* options);

}  // namespace sextant::capi

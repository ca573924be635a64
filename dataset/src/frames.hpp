#pragma once
// A trial's frames as the virtual camera takes them (include: [frames]): frames.count frames
// at frames.fps from 0.5 s before release (as `gyrorig render` starts), drawn with OSMesa on
// the calling thread, with the truth and the markers' image positions of each.
#include <vector>

#include "gyrorig/dataset/spec.hpp"
#include "gyrorig/dataset/trial_record.hpp"
#include "gyrorig/pipeline/trial.hpp"

namespace gyrorig::dataset::detail {

// The frames' times: clipped to the end of the trace (a short trial has fewer).
std::vector<double> frame_times(const sim::TruthTrace& trace, const FramesSpec& spec);

// Throws core::InputError for a drawn camera over the spec's bound or one renders/ refuses,
// renders::GlUnavailable without OSMesa.
FrameSet render_frames(const pipeline::TrialResult& trial, const FramesSpec& spec);

}  // namespace gyrorig::dataset::detail

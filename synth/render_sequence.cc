#include "synth/render_sequence.h"

namespace silmocap {

StatusOr<RenderSummary> RenderSequence(const RenderOptions& options,
                                       const std::string& out_dir,
                                       const std::function<void(int done, int total)>& progress,
                                       const RenderProvenance& provenance) {
  SILMOCAP_RETURN_IF_ERROR(options.Validate());
  SILMOCAP_ASSIGN_OR_RETURN(MotionClip clip, LoadMotionClip(options.motion, RenderBody(options)));
  SILMOCAP_ASSIGN_OR_RETURN(RenderSummary summary,
                            RenderClip(clip, options, out_dir, progress, provenance));
  summary.notes = clip.notes;
  return summary;
}

}  // namespace silmocap

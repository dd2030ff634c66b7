// ours: the sequence solver with the user who only corrects what is wrong
// (eval/sequence_user.h): the user looks at the automatic result on each key frame, states the
// orientation, the directions and the joints it got wrong there, and the solver solves the clip
// again with those as constraints.
#include "eval/sequence_user.h"
#include "experiments/run_method.h"

namespace silmocap {
namespace {

class OursMethod : public RunMethod {
 public:
  std::string_view name() const override { return "ours"; }

  bool uses_sequence() const override { return true; }

  StatusOr<MethodOutput> Run(const MethodContext& c) const override {
    SILMOCAP_ASSIGN_OR_RETURN(
        const std::vector<SolvedFrame> automatic,
        SolveSequence3d(c.sequence, c.keyframe_indices, UserInputs{}, c.config.solver));
    MethodOutput out;
    SILMOCAP_ASSIGN_OR_RETURN(
        out.inputs,
        SimulateSequenceUser(c.truth, c.key_frames, automatic, c.true_body, c.user, &out.counts));
    SequenceDecisions decisions;
    SILMOCAP_ASSIGN_OR_RETURN(
        out.solved,
        SolveSequence3d(c.sequence, c.keyframe_indices, out.inputs, c.config.solver, &decisions));
    if (decisions.refined) out.refine = decisions.refine;
    return out;
  }
};

}  // namespace

std::unique_ptr<RunMethod> MakeOursMethod() { return std::make_unique<OursMethod>(); }

}  // namespace silmocap

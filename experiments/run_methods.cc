// The registry of `run`'s methods (experiments/run_method.h): one line per method.
#include "experiments/run_method.h"

namespace silmocap {

std::vector<std::unique_ptr<RunMethod>> MakeRunMethods() {
  std::vector<std::unique_ptr<RunMethod>> methods;
  methods.push_back(MakePaperAutoMethod());
  methods.push_back(MakePaperMethod());
  methods.push_back(MakeOursAutoMethod());
  methods.push_back(MakeOursMethod());
  methods.push_back(MakeTaylorMethod());
  return methods;
}

}  // namespace silmocap

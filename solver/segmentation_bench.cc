// placeholder: filled by its owner
#include <benchmark/benchmark.h>

// placeholder: being written
#include "app/calc.h"
#include "app/cli_args.h"
namespace rotlab::app {
int runCalc(const std::vector<std::string>&) { throw UsageError("calc: not built yet"); }
}  // namespace rotlab::app

// placeholder: being written
#include "app/capture.h"
#include "app/cli_args.h"
namespace rotlab::app {
int runCapture(const std::vector<std::string>&) { throw UsageError("capture: not built yet"); }
}  // namespace rotlab::app

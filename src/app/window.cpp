// placeholder: being written
#include "app/window.h"
#include "app/cli_args.h"
namespace rotlab::app {
int runWindow(const std::vector<std::string>&) { throw UsageError("window: not built yet"); }
}  // namespace rotlab::app

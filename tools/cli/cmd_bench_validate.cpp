// shadebook bench validate: placeholder until the benchmark lands.
#include "command.hpp"
namespace shadebook::cli {
int bench_validate(Args) { return 2; }
}  // namespace shadebook::cli

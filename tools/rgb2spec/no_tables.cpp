// The generator is linked without the tables it makes.
#include "spectrad/color/detail/sigmoid_tables.h"

namespace spectrad::detail {
std::string_view embedded_sigmoid_table(RgbSpace /*space*/) { return {}; }
}  // namespace spectrad::detail

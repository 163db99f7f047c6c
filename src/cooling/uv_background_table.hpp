#pragma once
//! The text of data/cooling/uv_background.txt, compiled in by CMake
//! (src/cooling/uv_background_table.cpp.in) so runs need no data path.
#include <string_view>

namespace virial::cooling {

std::string_view uv_background_table_text();

}  // namespace virial::cooling

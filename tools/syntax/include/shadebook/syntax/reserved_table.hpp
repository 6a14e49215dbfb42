// shadebook/syntax/reserved_table.hpp: the words of reserved_word()'s table (syntax.hpp), for
// the test that compares every one of them, in every version, with glslang
// (tests/tools/syntax/reserved_glslang_test.cpp).
#pragma once

#include <string_view>
#include <vector>

namespace shadebook::syntax {

// Every word of the table, in no particular order.
std::vector<std::string_view> reserved_words();

}  // namespace shadebook::syntax

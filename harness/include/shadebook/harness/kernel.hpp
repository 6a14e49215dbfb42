// shadebook/harness/kernel.hpp: the harness's names for the library model (shadebook::library),
// which reads a library file's declarations and header contract once for every tool.
#pragma once

#include "shadebook/library/library.hpp"

namespace shadebook::harness {

using library::Contract;
using library::Dir;
using library::Edge;
using library::Field;
using library::flat_size;
using library::Function;
using library::Leaf;
using library::leaves;
using library::Library;
using library::LibraryFile;
using library::Op;
using library::Param;
using library::parse_library_file;
using library::parse_spec;
using library::parse_type;
using library::Scalar;
using library::scan_library;
using library::Signature;
using library::Spec;
using library::StructDef;
using library::StructTable;
using library::Type;

}  // namespace shadebook::harness

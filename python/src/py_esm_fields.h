// A decoded record (esm::decode's TypedRecord) as a Python dict.
#pragma once

#include "formats/esm/decode.h"
#include "py_common.h"

namespace lx::python {

// The keys are those of `lx esm dump --json`'s "fields", so that the two
// read alike; the values are Python's own: flags as ints rather than hex
// text, raw subrecords as bytes rather than sizes, LAND grids as NumPy
// arrays rather than a summary.
py::dict typed_fields(const esm::TypedRecord& rec, CodePage cp);
py::dict header_fields(const esm::Header& h, CodePage cp);

}  // namespace lx::python

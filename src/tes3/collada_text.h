// Collada text as Debian's Assimp (5.2.5) needs it, and the two facts of a
// Collada file's <asset> that decide where its content goes.
//
// Assimp before 5.4 refuses numeric element text that starts with
// whitespace ("<color>  0.05 0.05 0.05 1.0 </color>", as the Better Collada
// exporter writes it): upstream issues 4951 and 5591, fixed in Assimp 5.4.
// Trimming that text changes no value: every element trimmed here has an
// XML Schema type (numbers, lists, anyURI, enumerations) whose whitespace
// is collapsed by definition.
#pragma once

#include <string>
#include <string_view>

namespace lx::tes3 {

enum class ColladaUpAxis { X, Y, Z };

struct PreparedCollada {
  std::string text;                       // what Assimp reads
  ColladaUpAxis up = ColladaUpAxis::Y;    // <up_axis> of the document's <asset>; Y when absent, as COLLADA says
  std::string unit_meter;                 // the <unit meter="..."> attribute as written; empty when absent
};

// The document with the text of numeric, list, URI and enumeration
// elements trimmed, and the document's own <unit> element taken out (see
// models_assimp.cpp: OpenMW does not scale by it, Assimp 5.2.5 always
// would). Every other byte is kept. Never throws; text that is not XML
// comes back unchanged, for Assimp to refuse.
PreparedCollada prepare_collada(std::string_view xml);

}  // namespace lx::tes3

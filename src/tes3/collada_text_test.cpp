// prepare_collada: the text Assimp 5.2.5 reads (issues 4951, 5591) and
// the <asset> facts that place the content.
#include <gtest/gtest.h>

#include "tes3/collada_text.h"

namespace lx::tes3 {
namespace {

TEST(ColladaText, TrimsNumericAndListTextOnly) {
  std::string in =
      "<?xml version=\"1.0\"?>\n<COLLADA version=\"1.4.1\">\n"
      "<library_effects><color sid=\"c\">  0.05 0.1 0.2 1.0 </color>"
      "<float>\t79\n</float><author>  Anonymous  </author>"
      "<float_array id=\"a\" count=\"3\">\n 1 2\n 3 \n</float_array>"
      "<p> 0 1 2 </p><vcount> 3 </vcount><v> 0 0 1 1 2 2 </v>"
      "<matrix sid=\"transform\"> 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1  </matrix>"
      "<init_from> textures/x.dds </init_from></library_effects></COLLADA>";
  PreparedCollada p = prepare_collada(in);
  std::string want =
      "<?xml version=\"1.0\"?>\n<COLLADA version=\"1.4.1\">\n"
      "<library_effects><color sid=\"c\">0.05 0.1 0.2 1.0</color>"
      "<float>79</float><author>  Anonymous  </author>"
      "<float_array id=\"a\" count=\"3\">1 2\n 3</float_array>"
      "<p>0 1 2</p><vcount>3</vcount><v>0 0 1 1 2 2</v>"
      "<matrix sid=\"transform\">1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1</matrix>"
      "<init_from>textures/x.dds</init_from></library_effects></COLLADA>";
  EXPECT_EQ(p.text, want);
  EXPECT_EQ(p.up, ColladaUpAxis::Y);  // no <asset>: COLLADA's default
  EXPECT_EQ(p.unit_meter, "");
}

TEST(ColladaText, LeavesCommentsCdataAndOddTagsAlone) {
  std::string in =
      "<COLLADA><!-- <color> 1 2 3 </color> --><![CDATA[ <float> 4 </float> ]]>"
      "<color a='x>y'> 5 6 7 1 </color><color/><c:float> 8 </c:float><floats> 9 </floats></COLLADA>";
  PreparedCollada p = prepare_collada(in);
  EXPECT_EQ(p.text,
            "<COLLADA><!-- <color> 1 2 3 </color> --><![CDATA[ <float> 4 </float> ]]>"
            "<color a='x>y'>5 6 7 1</color><color/><c:float>8</c:float><floats> 9 </floats></COLLADA>");
}

TEST(ColladaText, ReadsTheRootAssetAndTakesOutItsUnit) {
  std::string in =
      "<COLLADA><asset><unit meter=\"0.0254\" name=\"inch\"/><up_axis> Z_UP </up_axis></asset>"
      "<library_geometries><geometry><asset><unit meter=\"2\"/><up_axis>X_UP</up_axis></asset></geometry>"
      "</library_geometries></COLLADA>";
  PreparedCollada p = prepare_collada(in);
  EXPECT_EQ(p.up, ColladaUpAxis::Z);
  EXPECT_EQ(p.unit_meter, "0.0254");
  // The root's unit is gone; a geometry's own asset (which Assimp ignores) stays.
  EXPECT_EQ(p.text,
            "<COLLADA><asset><up_axis>Z_UP</up_axis></asset>"
            "<library_geometries><geometry><asset><unit meter=\"2\"/><up_axis>X_UP</up_axis></asset></geometry>"
            "</library_geometries></COLLADA>");

  PreparedCollada open_close = prepare_collada("<COLLADA><asset><unit meter='5'></unit><up_axis>X_UP</up_axis></asset></COLLADA>");
  EXPECT_EQ(open_close.text, "<COLLADA><asset><up_axis>X_UP</up_axis></asset></COLLADA>");
  EXPECT_EQ(open_close.unit_meter, "5");
  EXPECT_EQ(open_close.up, ColladaUpAxis::X);
}

TEST(ColladaText, BrokenTextNeverThrowsAndKeepsItsBytes) {
  for (std::string s : {"", "not a model", "<COLLADA><color>  1", "<color a=\"unterminated>", "<!-- open", "<<>>"}) {
    PreparedCollada p = prepare_collada(s);
    EXPECT_EQ(p.text, s.find("<color>  1") != std::string::npos ? "<COLLADA><color>1" : s) << s;
  }
}

}  // namespace
}  // namespace lx::tes3

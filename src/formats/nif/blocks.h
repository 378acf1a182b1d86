// Every block family, for code that handles blocks of any type.
#pragma once

#include "formats/nif/controllers.h"
#include "formats/nif/extra_data.h"
#include "formats/nif/geometry.h"
#include "formats/nif/keyframes.h"
#include "formats/nif/lights.h"
#include "formats/nif/nodes.h"
#include "formats/nif/particles.h"
#include "formats/nif/properties.h"
#include "formats/nif/skinning.h"
#include "formats/nif/textures.h"

/* Every public header, included from C11. */
#include "gltf.h"
#include "io.h"
#include "mc/codec.h"
#include "mc/mesh.h"
#include "mc/quality.h"
#include "mc/status.h"
#include "mc/templates.h"
#include "meshio.h"
#include "segment.h"

int main(void) { return mc_status_str(MC_OK)[0] == 'o' ? 0 : 1; }

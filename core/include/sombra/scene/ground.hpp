#pragma once
// A receiver plane under any scene (the CLI's --ground): the thesis set Buddha and Hairball on a
// plane so their shadows fall somewhere; a lone file model, such as a CAD part, needs the same.
#include "sombra/scene/scene.hpp"

namespace sombra {

// Appends a ground quad (last mesh, "ground", facing +y) just below the scene's lowest point
// (by 1% of its largest extent). Under a point light higher than every position it covers the
// whole shadow of the scene's bounding box, as the procedural scenes' ground does; under any
// other light, the footprint widened by the largest extent on every side. The scene must not be
// empty.
void addGroundUnder(Scene& scene);

}  // namespace sombra

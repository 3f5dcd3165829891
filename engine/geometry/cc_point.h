#pragma once
// CCPoint: where a ball cutter touches the design surface (cutter contact), as opposed to the CL point
// (the ball centre) and the tool tip (centre minus the radius along Z).
#include <cstdint>

#include "engine/core/vec3.h"

namespace engine {

struct CCPoint {
  enum class Contact { None, Facet, Edge, Vertex };
  Vec3 position_mm;                 // on the design mesh
  Contact contact = Contact::None;  // which feature of the face the ball touches
  std::int64_t face = -1;           // face index in the design mesh (-1 when nothing is touched)
};

}  // namespace engine

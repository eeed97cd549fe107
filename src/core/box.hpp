// An axis-aligned box: quadrants, query windows and bounding boxes share it.
#pragma once

namespace mixquad {

struct Box {
  double xmin, ymin, xmax, ymax;
};

}  // namespace mixquad

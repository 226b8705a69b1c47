// The simple-boundary test (simple_rings_impl.hpp) for the float, fixed and
// exact kernels.
#include "simple_rings_impl.hpp"

namespace clipkit {

void set_simple_rings_method(SimpleRingsMethod m) {
  detail::t_simple_rings_method = m;
}

CLIPKIT_INSTANTIATE_SIMPLE_RINGS(FloatKernel)
CLIPKIT_INSTANTIATE_SIMPLE_RINGS(FixedKernel)
CLIPKIT_INSTANTIATE_SIMPLE_RINGS(ExactKernel)

}  // namespace clipkit

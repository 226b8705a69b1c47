// The simple-boundary test (simple_rings_impl.hpp) for the lazy exact kernel.
#include "simple_rings_impl.hpp"

namespace clipkit {

CLIPKIT_INSTANTIATE_SIMPLE_RINGS(LazyKernel)

}  // namespace clipkit

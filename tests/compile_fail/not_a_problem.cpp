// Must not compile: `not_a_problem` lacks key() and successors(). The build of this file is a
// test that expects the readable static_assert message from mhs::astar.
#include "mhs/search/astar.hpp"

struct not_a_problem {
  using state_type = int;
  using key_type = int;
  using cost_type = double;
};

int main() {
  const auto r = mhs::astar(
      not_a_problem{}, 0, [](int) { return true; }, [](int) { return 0.0; });
  return r.solved() ? 0 : 1;
}

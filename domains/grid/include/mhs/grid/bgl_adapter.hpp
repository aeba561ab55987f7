// Boost.Graph adapter: any BGL IncidenceGraph with an edge weight map is an mhs search problem
// (state = key = vertex descriptor). For integral descriptors (vecS) the key bound is
// num_vertices, so engines index nodes directly. Also builds a BGL graph from a grid_map with the
// same moves as grid_problem, for head-to-head checks against boost::astar_search.
#pragma once

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>
#include <concepts>
#include <cstdint>

#include "mhs/grid/grid_problem.hpp"
#include "mhs/grid/movingai.hpp"

namespace mhs::grid {

template <class Graph, class WeightMap> class bgl_problem {
public:
  using state_type = typename boost::graph_traits<Graph>::vertex_descriptor;
  using key_type = state_type;
  using cost_type = typename boost::property_traits<WeightMap>::value_type;

  bgl_problem(const Graph& g, WeightMap w) : g_(&g), w_(w) {}

  key_type key(state_type v) const { return v; }
  std::size_t key_bound() const requires std::unsigned_integral<key_type> {
    return num_vertices(*g_);
  }

  template <class Sink> void successors(state_type v, Sink&& sink) const {
    for (auto [e, end] = out_edges(v, *g_); e != end; ++e)
      sink(target(*e, *g_), get(w_, *e));
  }

private:
  const Graph* g_;
  WeightMap w_;
};

using boost_grid_graph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                          boost::property<boost::edge_weight_t, double>>;

/// One vertex per state of grid_problem<C> (its padded cell index), one directed edge per move.
template <connectivity C = connectivity::eight>
boost_grid_graph to_boost_graph(const grid_problem<C>& p) {
  boost_grid_graph g(p.key_bound());
  for (std::uint32_t s = 0; s < p.key_bound(); ++s) {
    if (!p.free(s)) continue;
    p.successors(s, [&](std::uint32_t t, double c) { add_edge(s, t, c, g); });
  }
  return g;
}

} // namespace mhs::grid

// Dense node storage plus a key -> node index map, shared by every engine.
// Nodes live in one vector (indices stay valid as it grows). Keys map to the node that currently
// owns them: through a flat array for dense_key_problem, otherwise an open-addressing hash table
// with linear probing. find/insert are O(1) expected; nothing is ever erased.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "mhs/search/concepts.hpp"

namespace mhs {

using node_index = std::uint32_t;
inline constexpr node_index no_node = std::numeric_limits<node_index>::max();

/// One search node. `h` caches every heuristic value, evaluated once per state.
template <class State, class Cost, std::size_t NumHeuristics>
struct search_node {
  State state;
  Cost g;
  std::array<Cost, NumHeuristics> h;
  node_index parent = no_node;
  std::uint8_t flags = 0;  ///< engine-defined bits (closed in anchor, closed in inadmissible, ...)
};

namespace detail {

/// Key -> index map for arbitrary hashable keys. Keys are read back from the owner's key vector,
/// so the table itself stores only 32-bit indices.
template <class Key, class Hash>
class hashed_key_index {
 public:
  node_index find(const Key& k, const std::vector<Key>& keys) const {
    if (slots_.empty()) return no_node;
    for (std::size_t i = slot_of(k);; i = (i + 1) & mask_) {
      const node_index n = slots_[i];
      if (n == no_node) return no_node;
      if (keys[n] == k) return n;
    }
  }

  /// Points k at node n (k may or may not be present already).
  void assign(const Key& k, node_index n, const std::vector<Key>& keys) {
    if ((count_ + 1) * 4 > slots_.size() * 3) grow(keys);
    for (std::size_t i = slot_of(k);; i = (i + 1) & mask_) {
      node_index& slot = slots_[i];
      if (slot == no_node) {
        slot = n;
        ++count_;
        return;
      }
      if (keys[slot] == k) {
        slot = n;
        return;
      }
    }
  }

 private:
  std::size_t slot_of(const Key& k) const {
    // Fibonacci mixing guards against weak std::hash implementations (identity on integers).
    const std::uint64_t h = static_cast<std::uint64_t>(Hash{}(k)) * 0x9E3779B97F4A7C15ull;
    return static_cast<std::size_t>(h >> 32 ^ h) & mask_;
  }

  void grow(const std::vector<Key>& keys) {
    std::vector<node_index> old = std::move(slots_);
    slots_.assign(old.empty() ? 1024 : old.size() * 2, no_node);
    mask_ = slots_.size() - 1;
    count_ = 0;
    for (node_index n : old)
      if (n != no_node) assign(keys[n], n, keys);
  }

  std::vector<node_index> slots_;
  std::size_t mask_ = 0;
  std::size_t count_ = 0;
};

}  // namespace detail

/// Node storage for problem P with NumHeuristics cached heuristic values per node.
template <search_problem P, std::size_t NumHeuristics>
class node_table {
 public:
  using state_type = typename P::state_type;
  using key_type = typename P::key_type;
  using cost_type = typename P::cost_type;
  using node = search_node<state_type, cost_type, NumHeuristics>;

  /// Memory one node costs across the engine (node, key, hash slots at <= 3/4 load, and an
  /// open-list entry plus position per queue), for turning a memory budget into max_nodes.
  static constexpr std::size_t bytes_per_node =
      sizeof(node) + sizeof(key_type) + 2 * sizeof(node_index) + NumHeuristics * (24 + sizeof(std::uint32_t));

  explicit node_table(const P& problem) {
    if constexpr (dense_key_problem<P>) dense_.assign(problem.key_bound(), no_node);
  }

  /// Forgets every node but keeps the memory, so a table reused across queries allocates
  /// (and faults in pages) only once. O(nodes) for dense keys.
  void clear() {
    if constexpr (dense_key_problem<P>) {
      for (const key_type& k : keys_) dense_[static_cast<std::size_t>(k)] = no_node;
    } else {
      hashed_ = {};
    }
    nodes_.clear();
    keys_.clear();
  }

  /// The node that currently owns key k, or no_node.
  node_index find(const key_type& k) const {
    if constexpr (dense_key_problem<P>) {
      return static_cast<std::size_t>(k) < dense_.size() ? dense_[static_cast<std::size_t>(k)]
                                                         : no_node;
    } else {
      return hashed_.find(k, keys_);
    }
  }

  /// Appends a node and makes it the owner of key k (replacing any earlier owner).
  node_index add(const key_type& k, node n) {
    const auto i = static_cast<node_index>(nodes_.size());
    nodes_.push_back(std::move(n));
    keys_.push_back(k);
    if constexpr (dense_key_problem<P>) {
      dense_[static_cast<std::size_t>(k)] = i;
    } else {
      hashed_.assign(k, i, keys_);
    }
    return i;
  }

  node& operator[](node_index i) { return nodes_[i]; }
  const node& operator[](node_index i) const { return nodes_[i]; }
  std::size_t size() const { return nodes_.size(); }

  /// States from the root to node i, following parent links.
  std::vector<state_type> path_to(node_index i) const {
    std::vector<state_type> path;
    for (; i != no_node; i = nodes_[i].parent) path.push_back(nodes_[i].state);
    return {path.rbegin(), path.rend()};
  }

 private:
  std::vector<node> nodes_;
  std::vector<key_type> keys_;  // key of every node, for hashing and for clear()
  std::vector<node_index> dense_;
  detail::hashed_key_index<key_type, typename key_hash_of<P>::type> hashed_;
};

}  // namespace mhs

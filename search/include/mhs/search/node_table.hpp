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
template <class State, class Cost, std::size_t NumHeuristics> struct search_node {
  State state;
  Cost g;
  std::array<Cost, NumHeuristics> h;
  node_index parent = no_node;
  std::uint8_t flags = 0; ///< engine-defined bits (closed in anchor, closed in inadmissible, ...)
};

namespace detail {

/// A growable array kept in fixed blocks of 2^BlockBits elements: growing never moves or copies
/// what is stored, so its cost is spread evenly instead of a pause proportional to the size
/// (which a time limit would feel) and references stay valid.
template <class T, unsigned BlockBits = 16> class block_vector {
public:
  T& operator[](std::size_t i) { return blocks_[i >> BlockBits][i & mask]; }
  const T& operator[](std::size_t i) const { return blocks_[i >> BlockBits][i & mask]; }
  std::size_t size() const { return size_; }
  void push_back(T v) {
    const std::size_t b = size_ >> BlockBits;
    if (b == blocks_.size()) blocks_.emplace_back().reserve(mask + 1);
    blocks_[b].push_back(std::move(v));
    ++size_;
  }
  /// Empties the array but keeps the blocks' memory.
  void clear() {
    for (auto& b : blocks_)
      b.clear();
    size_ = 0;
  }

private:
  static constexpr std::size_t mask = (std::size_t{1} << BlockBits) - 1;
  std::vector<std::vector<T>> blocks_;
  std::size_t size_ = 0;
};

/// Key -> index map for arbitrary hashable keys. Keys are read back from the owner's key vector;
/// each slot keeps the node index and 32 bits of the key's mixed hash, so a probe compares keys
/// only when the hashes agree, and growing re-places slots without reading a single key (the
/// rehash is a sequential pass, which keeps a time limit from being overshot by a big table).
template <class Key, class Hash> class hashed_key_index {
public:
  template <class Keys> node_index find(const Key& k, const Keys& keys) const {
    if (slots_.empty()) return no_node;
    const std::uint32_t tag = tag_of(k);
    for (std::size_t i = tag & mask_;; i = (i + 1) & mask_) {
      const slot& s = slots_[i];
      if (s.node == no_node) return no_node;
      if (s.tag == tag && keys[s.node] == k) return s.node;
    }
  }

  /// Points k at node n (k may or may not be present already).
  template <class Keys> void assign(const Key& k, node_index n, const Keys& keys) {
    if ((count_ + 1) * 4 > slots_.size() * 3) grow();
    const std::uint32_t tag = tag_of(k);
    for (std::size_t i = tag & mask_;; i = (i + 1) & mask_) {
      slot& s = slots_[i];
      if (s.node == no_node) {
        s = {n, tag};
        ++count_;
        return;
      }
      if (s.tag == tag && keys[s.node] == k) {
        s.node = n;
        return;
      }
    }
  }

private:
  struct slot {
    node_index node = no_node;
    std::uint32_t tag = 0;
  };

  static std::uint32_t tag_of(const Key& k) {
    // Fibonacci mixing guards against weak std::hash implementations (identity on integers).
    const std::uint64_t h = static_cast<std::uint64_t>(Hash{}(k)) * 0x9E3779B97F4A7C15ull;
    return static_cast<std::uint32_t>(h >> 32 ^ h);
  }

  void grow() {
    std::vector<slot> old = std::move(slots_);
    slots_.assign(old.empty() ? 1024 : old.size() * 2, slot{});
    mask_ = slots_.size() - 1;
    for (const slot& s : old) {
      if (s.node == no_node) continue;
      std::size_t i = s.tag & mask_;
      while (slots_[i].node != no_node)
        i = (i + 1) & mask_;
      slots_[i] = s;
    }
  }

  std::vector<slot> slots_;
  std::size_t mask_ = 0;
  std::size_t count_ = 0;
};

} // namespace detail

/// Node storage for problem P with NumHeuristics cached heuristic values per node.
template <search_problem P, std::size_t NumHeuristics> class node_table {
public:
  using state_type = typename P::state_type;
  using key_type = typename P::key_type;
  using cost_type = typename P::cost_type;
  using node = search_node<state_type, cost_type, NumHeuristics>;

  /// Memory one node costs across the engine (node, key, hash slots at <= 3/4 load, and an
  /// open-list entry plus position per queue), for turning a memory budget into max_nodes.
  static constexpr std::size_t bytes_per_node = sizeof(node) + sizeof(key_type) +
                                                4 * sizeof(node_index) +
                                                NumHeuristics * (24 + sizeof(std::uint32_t));

  explicit node_table(const P& problem) {
    if constexpr (dense_key_problem<P>) dense_.assign(problem.key_bound(), no_node);
  }

  /// Forgets every node but keeps the memory, so a table reused across queries allocates
  /// (and faults in pages) only once. O(nodes) for dense keys.
  void clear() {
    if constexpr (dense_key_problem<P>) {
      for (std::size_t i = 0; i < keys_.size(); ++i)
        dense_[static_cast<std::size_t>(keys_[i])] = no_node;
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
    for (; i != no_node; i = nodes_[i].parent)
      path.push_back(nodes_[i].state);
    return {path.rbegin(), path.rend()};
  }

private:
  detail::block_vector<node> nodes_;
  detail::block_vector<key_type> keys_; // key of every node, for hashing and for clear()
  std::vector<node_index> dense_;
  detail::hashed_key_index<key_type, typename key_hash_of<P>::type> hashed_;
};

} // namespace mhs

// Node storage shared by every engine, in two forms behind one interface (find, add, [], size,
// clear; path_to reads either):
// - keyed_node_table: nodes in the order they are made, plus a key -> node map (a flat array for
//   dense_key_problem, otherwise an open-addressing hash table with linear probing). A key can
//   pass to a fresh node, which engines that reopen expanded states need.
// - direct_node_table: a node's index is its key, for problems whose states are their own dense
//   keys (grid cells, graph vertices) and engines that never reopen. One array access finds a
//   node, neighbouring states are neighbours in memory, and clearing is O(1).
// node_table<P, NH, Reopens> picks the form. find/add are O(1) (expected, when hashed).
#pragma once

#include <algorithm>
#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#include "mhs/search/concepts.hpp"
#include "mhs/search/zeroed_array.hpp"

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
/// only when the hashes agree. Growing is incremental: a table twice the size takes new keys at
/// once, and every later assignment moves a few slots of the old one across (a moved slot
/// becomes a tombstone, so probes of the old table still pass it). The old table is empty well
/// before the new one fills, so no single assignment pauses for a whole rehash, which a time
/// limit would feel as an overshoot of tens of milliseconds.
template <class Key, class Hash> class hashed_key_index {
public:
  template <class Keys> node_index find(const Key& k, const Keys& keys) const {
    if (slots_.empty()) return no_node;
    const std::uint32_t tag = tag_of(k);
    // The new table has no tombstones: its probe is the plain one.
    for (std::size_t i = tag & mask_;; i = (i + 1) & mask_) {
      const slot& s = slots_[i];
      if (s.node == no_node) break;
      if (s.tag == tag && keys[s.node] == k) return s.node;
    }
    return old_.empty() ? no_node : probe_old(tag, k, keys);
  }

  /// Adds k -> n for a key known to be absent: no key is compared, no old slot searched.
  void insert_absent(const Key& k, node_index n) {
    if ((count_ + 1) * 4 > slots_.size() * 3) grow();
    migrate(moves_per_assignment);
    place({n, tag_of(k)});
    ++count_;
  }

  /// Points k at node n (k may or may not be present already).
  template <class Keys> void assign(const Key& k, node_index n, const Keys& keys) {
    if ((count_ + 1) * 4 > slots_.size() * 3) grow();
    migrate(moves_per_assignment);
    const std::uint32_t tag = tag_of(k);
    if (!old_.empty()) take_from_old(tag, k, keys);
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
  static constexpr node_index moved = no_node - 1; ///< a migrated slot of the old table
  /// The old table has 3/4 of its slots' worth of keys when the new one (twice its size) opens,
  /// and the new one takes 3/4 of its own before the next growth: 2 moves an assignment would
  /// just empty the old table in time; 4 leave room.
  static constexpr std::size_t moves_per_assignment = 4;

  static std::uint32_t tag_of(const Key& k) {
    // Fibonacci mixing guards against weak std::hash implementations (identity on integers).
    const std::uint64_t h = static_cast<std::uint64_t>(Hash{}(k)) * 0x9E3779B97F4A7C15ull;
    return static_cast<std::uint32_t>(h >> 32 ^ h);
  }

  template <class Keys>
  node_index probe_old(std::uint32_t tag, const Key& k, const Keys& keys) const {
    const std::size_t mask = old_.size() - 1;
    for (std::size_t i = tag & mask;; i = (i + 1) & mask) {
      const slot& s = old_[i];
      if (s.node == no_node) return no_node;
      if (s.node != moved && s.tag == tag && keys[s.node] == k) return s.node;
    }
  }

  void place(slot s) {
    std::size_t i = s.tag & mask_;
    while (slots_[i].node != no_node)
      i = (i + 1) & mask_;
    slots_[i] = s;
  }

  /// Moves key k from the old table into the new one, if it is still in the old one.
  template <class Keys> void take_from_old(std::uint32_t tag, const Key& k, const Keys& keys) {
    const std::size_t mask = old_.size() - 1;
    for (std::size_t i = tag & mask;; i = (i + 1) & mask) {
      slot& s = old_[i];
      if (s.node == no_node) return;
      if (s.node != moved && s.tag == tag && keys[s.node] == k) {
        place(s);
        s.node = moved;
        return;
      }
    }
  }

  /// Moves up to `budget` slots of the old table across; frees it once it is drained.
  void migrate(std::size_t budget) {
    if (old_.empty()) return;
    for (; budget > 0 && next_ < old_.size(); ++next_) {
      slot& s = old_[next_];
      if (s.node == no_node || s.node == moved) continue;
      place(s);
      s.node = moved;
      --budget;
    }
    if (next_ == old_.size()) old_ = {};
  }

  void grow() {
    migrate(old_.size()); // a growth before the last one drained: finish it (not reached)
    old_ = std::move(slots_);
    next_ = 0;
    slots_.assign(old_.empty() ? 1024 : old_.size() * 2, slot{});
    mask_ = slots_.size() - 1;
  }

  std::vector<slot> slots_, old_;
  std::size_t mask_ = 0;
  std::size_t next_ = 0;  ///< the next old slot to move
  std::size_t count_ = 0; ///< keys in both tables
};

/// The types both node tables name.
template <class P, std::size_t NumHeuristics> struct node_types {
  using state_type = typename P::state_type;
  using key_type = typename P::key_type;
  using cost_type = typename P::cost_type;
  using node = search_node<state_type, cost_type, NumHeuristics>;
};

} // namespace detail

/// Node storage for problem P with NumHeuristics cached heuristic values per node, in the order
/// the nodes are made.
template <search_problem P, std::size_t NumHeuristics>
class keyed_node_table : public detail::node_types<P, NumHeuristics> {
public:
  using typename detail::node_types<P, NumHeuristics>::key_type;
  using typename detail::node_types<P, NumHeuristics>::node;
  static constexpr bool reassigns_keys = true;

  /// Memory one node costs across the engine (node, key, hash slots at <= 3/4 load, and an
  /// open-list entry plus position per queue): what stop_condition::max_memory_bytes counts.
  static constexpr std::size_t bytes_per_node = sizeof(node) + sizeof(key_type) +
                                                4 * sizeof(node_index) +
                                                NumHeuristics * (24 + sizeof(std::uint32_t));

  explicit keyed_node_table(const P& problem) {
    if constexpr (dense_key_problem<P>) dense_.reserve(problem.key_bound());
  }

  /// Node indices run from 0 up to size(): open lists grow their index with them.
  static constexpr std::size_t index_bound() { return 0; }

  /// Forgets every node but keeps the memory, so a table reused across queries allocates
  /// (and faults in pages) only once. O(nodes) for dense keys.
  void clear() {
    if constexpr (dense_key_problem<P>) {
      for (std::size_t i = 0; i < keys_.size(); ++i)
        dense_[static_cast<std::size_t>(keys_[i])] = 0;
    } else {
      hashed_ = {};
    }
    nodes_.clear();
    keys_.clear();
  }

  /// The node that currently owns key k, or no_node.
  node_index find(const key_type& k) const {
    if constexpr (dense_key_problem<P>) {
      // Stored as index + 1, so 0 (never written) wraps to no_node.
      return static_cast<std::size_t>(k) < dense_.size()
                 ? static_cast<node_index>(dense_[static_cast<std::size_t>(k)] - 1)
                 : no_node;
    } else {
      return hashed_.find(k, keys_);
    }
  }

  /// Appends a node for key k, which has no node yet.
  node_index add(const key_type& k, node n) { return append(k, std::move(n), true); }
  /// Appends a node and makes it the owner of key k in place of the node that had it.
  node_index replace(const key_type& k, node n) { return append(k, std::move(n), false); }

  node& operator[](node_index i) { return nodes_[i]; }
  const node& operator[](node_index i) const { return nodes_[i]; }
  std::size_t size() const { return nodes_.size(); }

private:
  node_index append(const key_type& k, node n, bool fresh) {
    const auto i = static_cast<node_index>(nodes_.size());
    nodes_.push_back(std::move(n));
    keys_.push_back(k);
    if constexpr (dense_key_problem<P>) {
      dense_[static_cast<std::size_t>(k)] = i + 1;
    } else if (fresh) {
      hashed_.insert_absent(k, i);
    } else {
      hashed_.assign(k, i, keys_);
    }
    return i;
  }

  detail::block_vector<node> nodes_;
  detail::block_vector<key_type> keys_; // key of every node, for hashing and for clear()
  zeroed_array<node_index> dense_; ///< by key: its node's index + 1, or 0
  detail::hashed_key_index<key_type, typename key_hash_of<P>::type> hashed_;
};

/// A problem whose states are their own dense keys, so a node can live at its key's index.
template <class P>
concept self_keyed_dense_problem =
    dense_key_problem<P> && std::same_as<typename P::state_type, typename P::key_type>;

/// Node storage indexed by key (see the header comment). Memory for key_bound() nodes is
/// reserved up front but only the pages of states reached are ever touched. A key never passes to
/// a fresh node, so only engines that never reopen an expanded state can use it.
template <self_keyed_dense_problem P, std::size_t NumHeuristics>
class direct_node_table : public detail::node_types<P, NumHeuristics> {
public:
  using typename detail::node_types<P, NumHeuristics>::key_type;
  using typename detail::node_types<P, NumHeuristics>::node;
  static constexpr bool reassigns_keys = false;
  static_assert(std::is_trivially_destructible_v<node>);

  /// Memory one reached node costs (node, stamp, and an open-list entry plus position per
  /// queue): what stop_condition::max_memory_bytes counts.
  static constexpr std::size_t bytes_per_node =
      sizeof(node) + sizeof(std::uint32_t) + NumHeuristics * (24 + sizeof(std::uint32_t));

  explicit direct_node_table(const P& problem)
      : bound_(problem.key_bound()), nodes_(std::allocator<node>{}.allocate(bound_)) {
    try {
      stamps_.reserve(bound_); // zero pages, faulted in only where nodes are made
    } catch (...) {
      std::allocator<node>{}.deallocate(nodes_, bound_);
      throw;
    }
  }
  direct_node_table(const direct_node_table&) = delete;
  direct_node_table& operator=(const direct_node_table&) = delete;
  direct_node_table(direct_node_table&& o) noexcept
      : bound_(o.bound_), nodes_(std::exchange(o.nodes_, nullptr)), stamps_(std::move(o.stamps_)),
        stamp_(o.stamp_), size_(o.size_) {}
  direct_node_table& operator=(direct_node_table&&) = delete;
  ~direct_node_table() {
    if (nodes_) std::allocator<node>{}.deallocate(nodes_, bound_);
  }

  /// Forgets every node in O(1): a node exists only while its stamp is the current one.
  void clear() {
    size_ = 0;
    if (++stamp_ != 0) return;
    stamps_.zero(); // once every 2^32 - 1 clears
    stamp_ = 1;
  }

  /// Node indices are keys, below the problem's key bound.
  std::size_t index_bound() const { return bound_; }

  node_index find(const key_type& k) const {
    return k < bound_ && stamps_[k] == stamp_ ? static_cast<node_index>(k) : no_node;
  }

  /// Makes the node for key k, which must not exist yet.
  [[gnu::always_inline]] node_index add(const key_type& k, node n) {
    std::construct_at(nodes_ + k, std::move(n));
    stamps_[k] = stamp_;
    ++size_;
    return static_cast<node_index>(k);
  }

  node& operator[](node_index i) { return nodes_[i]; }
  const node& operator[](node_index i) const { return nodes_[i]; }
  std::size_t size() const { return size_; }

private:
  std::size_t bound_;
  node* nodes_;
  zeroed_array<std::uint32_t> stamps_;
  std::uint32_t stamp_ = 1;
  std::size_t size_ = 0;
};

/// States from the root to node i of either table, following parent links.
template <class Table>
std::vector<typename Table::state_type> path_to(const Table& table, node_index i) {
  std::vector<typename Table::state_type> path;
  for (; i != no_node; i = table[i].parent)
    path.push_back(table[i].state);
  return {path.rbegin(), path.rend()};
}

namespace detail {
template <class P, std::size_t NH, bool Direct> struct node_table_choice {
  using type = keyed_node_table<P, NH>;
};
template <class P, std::size_t NH> struct node_table_choice<P, NH, true> {
  using type = direct_node_table<P, NH>;
};
} // namespace detail

/// The node storage for an engine on P: direct when P's states are their own dense keys and the
/// engine never reopens an expanded state (Reopens false), keyed otherwise.
template <search_problem P, std::size_t NumHeuristics, bool Reopens = false>
using node_table =
    typename detail::node_table_choice<P, NumHeuristics,
                                       self_keyed_dense_problem<P> && !Reopens>::type;

} // namespace mhs

// N x N sliding-tile puzzle (8, 15, 24, ...): unit-cost blank moves, goal with the blank at
// index 0 and tile t at index t. The state is the tile array plus the blank's index; it is its
// own key. Solvability is a parity test, O(N^4) at worst, so unsolvable starts fail at once.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace mhs::puzzle {

template <int N> struct puzzle_state {
  static constexpr int size = N * N;
  std::array<std::uint8_t, size> tiles{};
  std::uint8_t blank = 0;

  friend bool operator==(const puzzle_state& a, const puzzle_state& b) {
    return a.tiles == b.tiles;
  }

  static puzzle_state goal() {
    puzzle_state s;
    for (int i = 0; i < size; ++i)
      s.tiles[i] = static_cast<std::uint8_t>(i);
    return s;
  }
  /// tiles must be a permutation of 0 .. N*N-1 (see parse_tiles).
  static puzzle_state from(const std::vector<int>& tiles) {
    puzzle_state s;
    for (int i = 0; i < size; ++i) {
      s.tiles[i] = static_cast<std::uint8_t>(tiles[static_cast<std::size_t>(i)]);
      if (tiles[static_cast<std::size_t>(i)] == 0) s.blank = static_cast<std::uint8_t>(i);
    }
    return s;
  }
};

template <int N> struct puzzle_state_hash {
  std::size_t operator()(const puzzle_state<N>& s) const {
    std::uint64_t h = 1469598103934665603ull; // FNV-1a over 8-byte words
    constexpr std::size_t n = puzzle_state<N>::size;
    for (std::size_t i = 0; i < n; i += 8) {
      std::uint64_t word = 0;
      std::memcpy(&word, s.tiles.data() + i, n - i < 8 ? n - i : 8);
      h = (h ^ word) * 1099511628211ull;
      h ^= h >> 29;
    }
    return static_cast<std::size_t>(h);
  }
};

template <int N> class sliding_puzzle {
public:
  using state_type = puzzle_state<N>;
  using key_type = puzzle_state<N>;
  using key_hash = puzzle_state_hash<N>;
  using cost_type = int;

  const key_type& key(const state_type& s) const { return s; }

  template <class Sink> void successors(const state_type& s, Sink&& sink) const {
    const int b = s.blank, r = b / N, c = b % N;
    const auto move = [&](int to) {
      state_type t = s;
      t.tiles[static_cast<std::size_t>(b)] = t.tiles[static_cast<std::size_t>(to)];
      t.tiles[static_cast<std::size_t>(to)] = 0;
      t.blank = static_cast<std::uint8_t>(to);
      sink(t, 1);
    };
    if (r > 0) move(b - N);
    if (r < N - 1) move(b + N);
    if (c > 0) move(b - 1);
    if (c < N - 1) move(b + 1);
  }
};

/// True when `s` can reach the goal: the permutation's parity equals the parity of the blank's
/// Manhattan distance to index 0 (every move is a transposition and moves the blank by one).
template <int N> bool solvable(const puzzle_state<N>& s) {
  int inversions = 0;
  for (int i = 0; i < N * N; ++i)
    for (int j = i + 1; j < N * N; ++j)
      inversions += s.tiles[i] > s.tiles[j];
  const int blank_distance = s.blank / N + s.blank % N;
  return (inversions % 2) == (blank_distance % 2);
}

/// The blank's moves along a path: U = row above (index - N), D, L = column to the left, R.
template <int N> std::string moves_of(const std::vector<puzzle_state<N>>& path) {
  std::string m;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const int d = path[i].blank - path[i - 1].blank;
    m += d == -N ? 'U' : d == N ? 'D' : d == -1 ? 'L' : 'R';
  }
  return m;
}

/// Replays a move string; returns false on an illegal move.
template <int N> bool replay(puzzle_state<N>& s, const std::string& moves) {
  for (char m : moves) {
    const int b = s.blank, r = b / N, c = b % N;
    int to = -1;
    if (m == 'U' && r > 0) to = b - N;
    if (m == 'D' && r < N - 1) to = b + N;
    if (m == 'L' && c > 0) to = b - 1;
    if (m == 'R' && c < N - 1) to = b + 1;
    if (to < 0) return false;
    s.tiles[static_cast<std::size_t>(b)] = s.tiles[static_cast<std::size_t>(to)];
    s.tiles[static_cast<std::size_t>(to)] = 0;
    s.blank = static_cast<std::uint8_t>(to);
  }
  return true;
}

} // namespace mhs::puzzle

// Sliding-tile heuristics for the goal with the blank at 0 and tile t at index t.
// Manhattan distance and misplaced tiles are consistent; linear conflict (Hansson, Mayer, Yung
// 1992) adds 2 moves per tile that must leave its goal row or column, and stays admissible.
// manhattan_plus_misplaced is inadmissible: an extra MHA* queue that prefers tidy boards.
// Each costs O(N^2) per state (linear conflict O(N^3)).
#pragma once

#include <cstdlib>

#include "mhs/puzzle/sliding_puzzle.hpp"

namespace mhs::puzzle {

struct manhattan {
  template <int N> int operator()(const puzzle_state<N>& s) const {
    int h = 0;
    for (int i = 0; i < N * N; ++i) {
      const int t = s.tiles[i];
      if (t != 0) h += std::abs(i / N - t / N) + std::abs(i % N - t % N);
    }
    return h;
  }
};

struct misplaced_tiles {
  template <int N> int operator()(const puzzle_state<N>& s) const {
    int h = 0;
    for (int i = 0; i < N * N; ++i)
      h += s.tiles[i] != 0 && s.tiles[i] != i;
    return h;
  }
};

struct linear_conflict {
  /// Fewest tiles to lift out of one line so that the rest are in goal order.
  /// `goal_pos[k]` is the position along the line that tile k must reach, or -1.
  template <int N> static int line_removals(const int (&goal_pos)[N]) {
    int pos[N];
    int count = 0;
    for (int k = 0; k < N; ++k)
      pos[k] = goal_pos[k];
    for (;;) {
      int worst = -1, worst_conflicts = 0;
      for (int a = 0; a < N; ++a) {
        if (pos[a] < 0) continue;
        int c = 0;
        for (int b = 0; b < N; ++b)
          if (b != a && pos[b] >= 0 && ((a < b) != (pos[a] < pos[b]))) ++c;
        if (c > worst_conflicts) worst_conflicts = c, worst = a;
      }
      if (worst < 0) return count;
      pos[worst] = -1;
      ++count;
    }
  }

  template <int N> int operator()(const puzzle_state<N>& s) const {
    int extra = 0;
    for (int line = 0; line < N; ++line) {
      int row_goal[N], col_goal[N];
      for (int k = 0; k < N; ++k) {
        const int tr = s.tiles[line * N + k]; // k-th cell of row `line`
        row_goal[k] = (tr != 0 && tr / N == line) ? tr % N : -1;
        const int tc = s.tiles[k * N + line]; // k-th cell of column `line`
        col_goal[k] = (tc != 0 && tc % N == line) ? tc / N : -1;
      }
      extra += line_removals<N>(row_goal) + line_removals<N>(col_goal);
    }
    return manhattan{}(s) + 2 * extra;
  }
};

struct manhattan_plus_misplaced {
  template <int N> int operator()(const puzzle_state<N>& s) const {
    return manhattan{}(s) + misplaced_tiles{}(s);
  }
};

} // namespace mhs::puzzle

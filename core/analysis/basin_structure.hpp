// basin_structure.hpp: how predictable the final state of a basin map is, read from its labels
// alone (a grid of nx × ny cells, label[iy * nx + ix]; every distinct label is one basin).
//
//  * Basin entropy (Daza et al., Sci. Rep. 2016): the grid cut into boxes of box × box cells (the
//    edge's partial boxes left out); a box's entropy is −Σ p ln p over the shares of the labels in
//    it. S_b is the mean over all boxes, S_bb the mean over the boxes that hold more than one label
//    (the boundary boxes). S_bb > ln 2 is sufficient for a fractal boundary (their log 2 criterion;
//    below it the test says nothing).
//  * The uncertainty exponent (Grebogi et al., 1983), read on the grid: f(ε) is the share of cells
//    whose (2ε+1)² neighbourhood holds another label, for ε = 1 … ε_max cells; f ∝ ε^α, and α is
//    the least-squares slope of ln f against ln ε, with its 95 % interval from the slope's standard
//    error (Student's t). The boundary's box-counting dimension is 2 − α: 1 for a smooth curve
//    (α = 1), above 1 for a fractal one.
//  * The Wada test by merging (Daza et al., Sci. Rep. 2018): for each basin, the map of that basin
//    against all others merged has a boundary; when every one of them lies on the whole map's
//    boundary and the whole boundary on each (Hausdorff distance, in cells, at most
//    wada_max_share of the grid's shorter side, and at least 3 cells), every boundary point
//    touches every basin: the map is Wada. Needs three basins or more. (Newton's basins of z³ − 1
//    on 400 × 400 cells: 4 cells; three stripes of 80 cells: 80.)
//
//   const BasinStructure s = StructureOfBasins(labels, nx, ny);
//   s.boundary_entropy > std::log(2.0);   // fractal boundary (sufficient)
#pragma once

#include <string>
#include <vector>

namespace magpend {

struct BasinStructureOptions {
  int box = 5;          // box side for the entropies, cells (>= 2)
  int max_epsilon = 8;  // largest ε of the uncertainty exponent, cells (>= 3)
  // Hausdorff distance below which the boundaries coincide, as a share of the shorter side
  double wada_max_share = 0.02;
  bool IsValid(std::string* why) const;
};

struct BasinStructure {
  bool ok = false;
  std::string message;            // why not ok (a grid too small, one basin only)
  int basins = 0;                 // distinct labels
  double entropy = 0.0;           // S_b, nats
  double boundary_entropy = 0.0;  // S_bb, nats (0 when no box holds two labels)
  int boxes = 0, boundary_boxes = 0;
  bool fractal_by_log2 = false;           // S_bb > ln 2
  std::vector<int> epsilons;              // cells
  std::vector<double> uncertain;          // f(ε), shares
  double alpha = 0.0;                     // uncertainty exponent
  double alpha_lo = 0.0, alpha_hi = 0.0;  // its 95 % interval
  double dimension = 0.0;                 // 2 − α
  double wada_distance = 0.0;             // largest Hausdorff distance of a merged boundary, cells
  bool wada = false;                      // three basins or more, every boundary the same
};

BasinStructure StructureOfBasins(const std::vector<int>& labels, int nx, int ny,
                                 const BasinStructureOptions& options = {});

}  // namespace magpend

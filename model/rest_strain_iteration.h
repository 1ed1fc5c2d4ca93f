// The iteration both rest-strain solves share (model/rest_strain.h on a two-body joint's
// pose, model/tree_rest_strain.h on a tree's coordinates): steps from a start until the
// residual G is under the tolerance, the steps run out, or no step is found.
#pragma once

namespace ankle {

// One iteration's end: where it stopped, and whether it stopped because its steps ran out
// (else: it converged, or no step reduced |G|, or the numbers went non-finite).
template <class Point, class Vector, class Matrix>
struct RestStrainIterate {
    Point q;
    Vector g;
    Matrix J;
    bool solved = false;
    bool out_of_steps = false;
    int steps = 0;
};

// Iterates from `start` until Σ|G_i| < tolerance, `max_steps` steps, or `step` (which moves
// `it` and says whether it could) finds no step; G.at(q, g, &J) evaluates the residual.
template <class Iterate, class Residual, class Point, class Step>
Iterate iterateRestStrainFrom(Residual& G, const Point& start, int max_steps, double tolerance, Step&& step) {
    Iterate it;
    it.q = start;
    G.at(it.q, it.g, &it.J);
    for (;; ++it.steps) {
        if (!it.g.allFinite()) break;
        if (it.g.cwiseAbs().sum() < tolerance) {
            it.solved = true;
            break;
        }
        if (it.steps >= max_steps) {
            it.out_of_steps = true;
            break;
        }
        if (!step(it)) break;
    }
    return it;
}

}  // namespace ankle

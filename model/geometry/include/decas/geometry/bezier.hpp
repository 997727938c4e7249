// bezier.hpp -- floating-point Bezier geometry shared by the analysis and the importers:
// evaluation and subdivision (de Casteljau) and the flatness bound of a control polygon.
//
// Not part of the bit-exact kernel: nothing here reaches the RTL. Every function computes
// (1 - u) * a + u * b per axis in the same order, so a point evaluated here equals the point
// the analysis measured before this code was shared. Throws nothing.
#pragma once

#include <vector>

#include "decas/kernel/path.hpp"

namespace decas {

using DPoint = std::vector<double>;  // one coordinate per axis, in BLU

// B(u) of the control points `points` (de Casteljau).
DPoint bezier_point(const std::vector<DPoint>& points, double u);

// B(u) of an integer segment, in doubles (a rational one by its homogeneous form, projected).
DPoint bezier_point(const Segment& segment, double u);

// A rational segment's homogeneous control points (w x_0, ..., w x_{n-1}, w), x in BLU and
// w the weight relative to the largest; a polynomial segment's with w = 1. The curve is the
// projection (divide by the last coordinate) of the polynomial Bezier curve of these points.
std::vector<DPoint> to_homogeneous(const Segment& segment);
DPoint project(const DPoint& homogeneous);

// The control points of `segment` as doubles, in BLU (its fraction bits applied).
std::vector<DPoint> to_dpoints(const Segment& segment);

// One axis: B(u) of the n+1 values w[0..n], computed in place (w is scratch afterwards).
double de_casteljau_in_place(double* w, int n, double u);

// Splits a control polygon at u = 1/2 into the two halves of the curve.
void split_half(const std::vector<DPoint>& control, std::vector<DPoint>& left, std::vector<DPoint>& right);

// Splits a curve at u, on flat arrays (point k, axis i at [k * axes + i]; degree + 1 points
// each): `left` gets the control points of [0, u], `right` those of [u, 1]. For inner loops
// that must not allocate (the chord baseline's deviation bound). left/right must not alias
// control.
void split_at(const double* control, int degree, int axes, double u, double* left, double* right);

// Largest distance of the inner control points from the chord: bounds the curve's deviation
// from the chord (convex hull property).
double flatness(const std::vector<DPoint>& control);

double squared_distance(const DPoint& a, const DPoint& b);

}  // namespace decas

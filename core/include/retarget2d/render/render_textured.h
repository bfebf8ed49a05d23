#pragma once
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

namespace retarget2d {

// Draws a 2D triangle mesh textured with the picture it was cut from, in painter's order, on a
// transparent canvas: each triangle maps its texture positions affinely to its canvas positions
// (bilinear texture lookup, alpha composited over what is already drawn).
//   texture  BGRA (CV_8UC4)
//   T        #V by 2 texture positions, pixels of `texture`
//   V        #V by 2 canvas positions, pixels
//   F        #F by 3 triangles
//   order    face indices, back to front; empty: 0 .. #F-1
//   returns  canvas.height by canvas.width BGRA
cv::Mat render_textured(const cv::Mat& texture, const Eigen::MatrixX2d& T, const Eigen::MatrixX2d& V,
                        const Eigen::MatrixX3i& F, cv::Size canvas, const std::vector<int>& order = {});

// Paints over the transparent holes of a rendered character smaller than `max_area` pixels (the slits cut
// between overlapping legs, where they have not opened onto the background), from the colours around them.
//   bgra  CV_8UC4, changed in place
void fill_small_holes(cv::Mat& bgra, double max_area);

// The faces with a corner on a slit: a mesh boundary vertex past which (three pixels out, at rest) the
// drawing is still opaque, so the boundary there is a cut through the drawing, not its outline.
//   texture  BGRA the mesh was cut from;  T  #V by 2 rest positions (its pixels);  F  #F by 3
// Returns #F flags.
std::vector<bool> slit_faces(const cv::Mat& texture, const Eigen::MatrixX2d& T, const Eigen::MatrixX3i& F);

// The stretches of a mesh's boundary that run along cuts: each, in the boundary's order, the vertices
// whose rest positions lie on a cut (within two and a half pixels), from one side of its mouth up the cut
// and back down the other.
//   cuts  CV_8U, nonzero on the cuts, in the pixels T is in (TargetCharacter::flanks)
//   T     #V by 2 rest positions;  F  #F by 3
std::vector<std::vector<int>> boundary_along(const cv::Mat& cuts, const Eigen::MatrixX2d& T,
                                            const Eigen::MatrixX3i& F);

// A slit character (target_from_image) drawn: render_textured; the gap each of `gussets` has opened (its
// stretch of boundary closed across its ends) painted from its rims, as the body the cut-free leg swings
// over would show there; the cracks of slits barely open closed (gaps narrower than about 2 `grow`
// pixels between faces beside a slit, slit_faces) and painted from their rims; then fill_small_holes up
// to `pinhole` pixels. A slit opened wider shows what lies behind it between the two edges as the mesh
// draws them.
//   order    face indices back to front (empty: 0 .. #F-1), as render_textured's
//   beside   slit_faces(texture, T, F), which depends on the rest pose only: computed once for many
//            frames (empty: computed here)
//   gussets  boundary_along(the flank cuts, T, F), also of the rest pose only
cv::Mat render_slit(const cv::Mat& texture, const Eigen::MatrixX2d& T, const Eigen::MatrixX2d& V,
                    const Eigen::MatrixX3i& F, cv::Size canvas, double grow, double pinhole,
                    const std::vector<int>& order = {}, const std::vector<bool>& beside = {},
                    const std::vector<std::vector<int>>& gussets = {});

} // namespace retarget2d

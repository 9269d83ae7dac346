#pragma once
// Method ofts: omnidirectional frustum-traced shadows (Wyman, Hoetzlein and Lefohn's irregular
// z-buffer, 2015/2016, made omnidirectional with six light frusta as in the thesis, Sec. 8.2.3).
// Per light: the cube faces whose frusta meet the view's part of the scene (CPU culling, the
// bitmask of cube's efc), the irregular z-buffer of the G-buffer samples on the light-space grid
// of light_grids/light_grid.hpp (options.lightGrid.oftsSize texels per face) with a window of the
// texels holding samples per face (the tight fit), a sample whose texel is not known to within the
// grid's margin in the lists of every texel its error box meets (up to 16 a side, on its face and
// on the neighbours across the face edges the box reaches; the nodes beyond a sample's first from
// a pool of two per pixel, testHooks.oftsPoolNodes in tests; a sample whose nodes do not fit, or
// whose box is wider, has no bound or meets a culled face, joins the list of samples every
// triangle tests, one invocation per triangle), and a traversal of every triangle over the texels its
// conservative coverage meets within those windows, testing their samples with the reference's
// decision (rt's), already shadowed samples skipped, and with oftsDepthBound texels whose samples
// are all certainly nearer the light than the triangle skipped. The coverage is walked by a
// compute shader or rasterized (oftsCoverage, ofts_coverage.hpp); the compute walk queues a
// coverage of more than 16 x 16 texels as tiles of 16 x 16, a work group each (a queue of one tile
// per texel tile of every face and layer, testHooks.oftsTileEntries in tests; a tile that does not
// fit its triangle's invocation walks). With
// oftsReprojectionThreshold > 0 (compute coverage only; with raster an OptionError naming it) a
// heat map of oftsHeatSize texels per face counts the samples, and
// per face the rectangle of heat texels over the threshold gets a layer of heads over it alone
// (with oftsReprojectionRectangles K > 1: that rectangle cut into sqrt(K) x sqrt(K) equal parts,
// each part's heat texels over the threshold bounded by a rectangle with a layer of its own), which
// the samples in it join (the first rectangle holding them) and the traversal covers too; faces
// without samples are skipped. The mask is the reference's whatever the grid and options. Stages: "ofts_clear",
// ("ofts_heat", "ofts_projections" with reprojection), "ofts_izb", "ofts_traversal" (the compute
// walk and its tiles or the draw, and the every-triangle samples' tests), "ofts_resolve"; count
// "ofts_active_faces". With options.workCounters and the
// compute coverage, summed over the frame's lights: "ofts_samples", "ofts_triangle_sample_tests"
// (decisions, of the lists' samples not yet shadowed and of the samples that test every
// triangle), "ofts_every_triangle_samples", "ofts_texel_visits" (texels whose list a triangle
// walks, not skipped by the depth bound), "ofts_list_length" (the samples of the lists walked),
// "ofts_pool_nodes" (the pool's nodes taken), "ofts_pool_full_samples" (samples that test
// every triangle because their nodes did not fit the pool), "ofts_face_crossing_samples" (samples
// listed on several faces) and "ofts_wide_box_samples" (listed samples whose box spans more than 4
// texels a side on a face), with
// "ofts_triangle_sample_tests_per_sample", "ofts_list_length_mean" (per visit) and
// "ofts_list_length_p99" (over the visits).
#include <memory>

#include "shadow_method.hpp"

namespace sombra::gpu {

std::unique_ptr<ShadowMethod> createOftsMethod(const MethodSetup& setup);
uint64_t oftsMemoryEstimate(const WorkloadSize& size);

}  // namespace sombra::gpu

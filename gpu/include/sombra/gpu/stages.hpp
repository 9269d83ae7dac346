#pragma once
// The names of the timed stages in Rendering::stageMs and PathTimes (namespace stage), and of what
// methods count per frame in PathTimes::frameCounts (namespace count): one spelling for the
// renderer, the methods and every report.
#include <cstdint>
#include <string>

namespace sombra::gpu::stage {

inline constexpr const char* kTotal = "total";    // the whole frame, G-buffer to shading, timed stage by stage
// The whole frame timed by two timestamps alone, with no barrier between the stages (Timing::Frame)
inline constexpr const char* kTotalFrame = "total_frame";
inline constexpr const char* kShadow = "shadow";  // the method's stages: total - gbuffer - shading
inline constexpr const char* kGBuffer = "gbuffer";
inline constexpr const char* kShading = "shading";
// With several lights, the GPU time of the method's stages for light i (0-based, in the order of
// FrameView::lights): "shadow_light0", "shadow_light1", ...; their sum is about kShadow.
inline std::string shadowOfLight(uint32_t light) { return "shadow_light" + std::to_string(light); }
// Session::updatePositions(): the wall time of moving the scene before a frame (CPU and the GPU
// work it waits for: uploads, adjacency, acceleration structures, a method made again)
inline constexpr const char* kUpdate = "update";
// The part of kUpdate spent setting the method up again on the moved scene: present only where it
// was (MethodTraits::positionUpdate says where; a method that updates in place falls back to it
// where the welding changed the adjacency's counts)
inline constexpr const char* kUpdateSetUp = "update_setup";
// rt-cpu: Embree's BVH of the scene, built once (in the times of the first frame it renders)
inline constexpr const char* kBvhBuild = "bvh_build";
// rt
inline constexpr const char* kAccelerationBuild = "as_build";
inline constexpr const char* kShadowRays = "shadow_rays";
// View-sample hierarchies (ptsv; Fig. 8.4's decomposition)
inline constexpr const char* kHierarchy = "hierarchy";
inline constexpr const char* kFrusta = "frusta";
inline constexpr const char* kTraversal = "traversal";
inline constexpr const char* kResolve = "resolve";
// dpsv: frusta, then the TOP tree's insertion and node depths
inline constexpr const char* kTreeBuild = "tree_build";
// dpsv's stack traversal: the careful traversal of the samples its float filter ("traversal") leaves
inline constexpr const char* kCarefulTraversal = "careful_traversal";
// Light-space grids. dpm: the conservative binning of the triangles, the per-sample lookup
inline constexpr const char* kDpmBin = "dpm_bin";
inline constexpr const char* kDpmLookup = "dpm_lookup";
// ofts: the clears, the heat map and the reprojected rectangles (with reprojection), the irregular
// z-buffer, the triangles' traversal, the mask
inline constexpr const char* kOftsClear = "ofts_clear";
inline constexpr const char* kOftsHeat = "ofts_heat";
inline constexpr const char* kOftsProjections = "ofts_projections";
inline constexpr const char* kOftsIzb = "ofts_izb";
inline constexpr const char* kOftsTraversal = "ofts_traversal";
inline constexpr const char* kOftsResolve = "ofts_resolve";
// Stencil shadow volumes
inline constexpr const char* kCameraCount = "camera_count";
inline constexpr const char* kSilhouette = "silhouette";
inline constexpr const char* kEdgeRanges = "edge_ranges";
// hssv's edge clusters: the list of the clusters their bounds do not skip for the light
inline constexpr const char* kClusterList = "cluster_list";
// hssv: the CPU build and upload of its octree, in the first frame whose light is in it (a CPU
// stage, so its name ends in "_cpu" as Rendering::stageMs says)
inline constexpr const char* kOctreeBuild = "octree_build_cpu";
// hssv: the CPU build and upload of its edge clusters, in the first frame whose light takes them
inline constexpr const char* kEdgeClustersBuild = "edge_clusters_cpu";
inline constexpr const char* kSides = "sides";
inline constexpr const char* kCaps = "caps";
inline constexpr const char* kMask = "mask";
// Shadow maps: the layered depth pass, and the lookup of the G-buffer samples that writes the mask
inline constexpr const char* kShadowMap = "shadow_map";
inline constexpr const char* kMapLookup = "map_lookup";
// CPU stages of cpusv
inline constexpr const char* kSilhouetteCpu = "silhouette_cpu";
inline constexpr const char* kVolumeCpu = "volume_cpu";
inline constexpr const char* kUploadCpu = "upload_cpu";

}  // namespace sombra::gpu::stage

namespace sombra::gpu::count {

// Every method: the pixels it left in doubt, summed over the lights (Rendering::redecidedPixels
// on a read-back frame)
inline constexpr const char* kRedecidedPixels = "redecided_pixels";
// Shadow maps: the faces or paraboloids drawn, summed over the lights (Fig. 4.7)
inline constexpr const char* kShadowMapLayers = "shadow_map_layers";
// Stencil shadow volumes: the lights counted with z-fail
inline constexpr const char* kZFailLights = "z_fail_lights";
// ofts: the light's faces covered, summed over the lights
inline constexpr const char* kOftsActiveFaces = "ofts_active_faces";
// hssv: the lights whose silhouette took brute force (beyond the octree and its outside hierarchy,
// or any light once the scene has moved)
inline constexpr const char* kHssvBruteForceLights = "hssv_brute_force_lights";

// Work counters (MethodOptions::workCounters): each is a sum over the frame's samples and lights;
// the names listed as histograms also give "<name>_p99" (WorkCounters::addCounts), and the ratios
// ending in "_per_sample" or "_mean" are derived per frame.
// mtsv: samples decided, tree nodes and triangles tested
inline constexpr const char* kMtsvSamples = "mtsv_samples";
inline constexpr const char* kMtsvNodes = "mtsv_nodes";                    // also a histogram
inline constexpr const char* kMtsvTriangleTests = "mtsv_triangle_tests";  // also a histogram
inline constexpr const char* kMtsvNodesPerSample = "mtsv_nodes_per_sample";
inline constexpr const char* kMtsvTriangleTestsPerSample = "mtsv_triangle_tests_per_sample";
// dpsv: samples decided and TOP tree nodes visited
inline constexpr const char* kDpsvSamples = "dpsv_samples";
inline constexpr const char* kDpsvNodes = "dpsv_nodes";  // also a histogram
inline constexpr const char* kDpsvNodesPerSample = "dpsv_nodes_per_sample";
// dpm: samples looked up, triangles tested, list lengths, samples that tested every triangle
inline constexpr const char* kDpmSamples = "dpm_samples";
inline constexpr const char* kDpmTriangleTests = "dpm_triangle_tests";  // also a histogram
inline constexpr const char* kDpmListLength = "dpm_list_length";        // also a histogram
inline constexpr const char* kDpmEveryTriangleSamples = "dpm_every_triangle_samples";
inline constexpr const char* kDpmTriangleTestsPerSample = "dpm_triangle_tests_per_sample";
inline constexpr const char* kDpmListLengthPerSample = "dpm_list_length_per_sample";
// ofts (compute coverage): samples, triangle-sample tests, texels visited, list lengths, the list
// pool's nodes taken and the samples it had no room for, the samples listed on several faces and
// those whose box spans more than 4 texels a side
inline constexpr const char* kOftsSamples = "ofts_samples";
inline constexpr const char* kOftsTriangleSampleTests = "ofts_triangle_sample_tests";
inline constexpr const char* kOftsTexelVisits = "ofts_texel_visits";
inline constexpr const char* kOftsListLength = "ofts_list_length";  // also a histogram
inline constexpr const char* kOftsEveryTriangleSamples = "ofts_every_triangle_samples";
inline constexpr const char* kOftsPoolNodes = "ofts_pool_nodes";
inline constexpr const char* kOftsPoolFullSamples = "ofts_pool_full_samples";
inline constexpr const char* kOftsFaceCrossingSamples = "ofts_face_crossing_samples";
inline constexpr const char* kOftsWideBoxSamples = "ofts_wide_box_samples";
inline constexpr const char* kOftsTriangleSampleTestsPerSample = "ofts_triangle_sample_tests_per_sample";
inline constexpr const char* kOftsListLengthMean = "ofts_list_length_mean";
// ptsv and cptsv: "<method>_" + each of these, the per-level ones + "_level<k>" (k >= 1)
inline constexpr const char* kSampleTests = "sample_tests";
inline constexpr const char* kCellTests = "cell_tests";
inline constexpr const char* kCellsSettled = "cells_settled";
inline constexpr const char* kClusterTests = "cluster_tests";
inline constexpr const char* kClustersSettled = "clusters_settled";

}  // namespace sombra::gpu::count

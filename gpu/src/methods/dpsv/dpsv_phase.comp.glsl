#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_ballot : require
// A phase of the build (dpsv_insert.glslh), between two of its dispatches: lists for round
// pc.round the present triangles of keys [pc.keys.x, pc.keys.y), none listed before. Between the
// build's dispatches a listed triangle is kAsking, kInserted or kCovered, so kPending is one not
// yet listed.
layout(local_size_x = 64) in;

#include "dpsv_common.glslh"
#include "linear_invocation.glslh"
#include "dpsv_rounds.glslh"

void main() {
  uint key = pc.keys.x + linearInvocation();
  if (key >= pc.keys.y) return;
  uint t = triangleOfKey(key);
  if (t < pc.triangleCount && build[t].state == kPending) listPending(t, pc.round);
}

#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_ballot : require
// Per view sample, the TOP tree from the root: at an edge node it goes to the intersection child
// where its ray may cross the plane within that child's crossing range, to the outside child
// unless surely inside the plane and to the inside node unless surely outside; at a capping node
// it takes the triangle's decision and, lit by it, goes on to the front child; a node whose
// subtree is all farther from the light than the sample is skipped. It stops at the first
// triangle that shadows the sample; a sample that no triangle shadows for sure but one may is in
// doubt. The sample is its exact position's box (sampleBounds()) and depth bound throughout.
//
// A float pass, the exact decisions after it. At a capping node the traversal classifies the box
// against the triangle's frustum (classifyBounds()) from the planes on its way down: the node is
// reached only through the triangle's three edge nodes, each inside node visited unless the box is
// surely outside the edge's plane, so the frustum's box is outside only by the capping plane and
// inside where it is surely inside that one and, as the way down recorded, the three edge planes
// (kEdgesInside). A triangle the box straddles waits in a short list (kPendingSize) for its exact
// decision (sampleDecision()), taken once the traversal is done or the list full: the traversal
// goes on past it as past a lit one and stops at a triangle whose frustum holds the box. It visits
// the nodes of the traversal that decides each triangle on reaching it, and more only where one of
// the waiting triangles shadows the sample: the verdict is the same. The loop keeps no state of
// the exact decisions (SampleView), which run for the lanes of a subgroup together.
//
// The stack traversal of each sample alone takes two passes (kPass): the float filter
// (filterVerdict()), the same visits with nothing of the exact decisions, the list or the climb in
// its loop, decides the samples that no straddled triangle leaves in doubt; the careful traversal
// (verdictUnder()) takes the others, about 1% on the anchor scene. lavapipe makes the careful
// pass's shader 16,988 x86 instructions, 4,499 of them naming the stack pointer, the filter's
// 3,885 and 606 (docs/PERFORMANCE.md).
//
// Stack, stackless and hybrid traversals (Mora et al. 2016) visit the same nodes in other orders:
// a node whose children all fit on the stack hands them over to it (each a subtree done alone);
// otherwise the traversal goes down its first child and, done with a subtree, climbs to the
// parent by the tree's links and takes the parent's next child, deciding the parent's plane
// again. A triangle's record (its edge nodes and capping node) entered with room on the stack for
// all its children is visited at once, its inside nodes taken without the stack. kStackSize 0 is
// stackless, a small one hybrid, a large one the stack traversal (which goes on stacklessly
// instead of overflowing). With kCoherent (and a stack) the samples of a
// subgroup share the stack (coherentShadowed): one node at a time for all, so that a SIMD device
// (lavapipe) runs each node's code once for the samples that visit it instead of every node
// kind's code, masked, for lanes at different nodes.
layout(local_size_x = 64) in;

layout(constant_id = 0) const int kStackSize = 8;
layout(constant_id = 1) const bool kCoherent = true;
// With MethodOptions::workCounters: per sample, the nodes its traversal enters (one skipped by
// depth included; a stackless climb back to a parent enters nothing new; none where
// unknownSampleInDoubt() decides) into sum kNodesSum and histogram 0, and the sample into sum
// kSamplesSum (dpsv_method.hpp's keys).
layout(constant_id = 2) const bool kCountWork = false;
const uint kSamplesSum = 0u, kNodesSum = 1u, kWorkSums = 2u;
// The samples this dispatch decides (dpsv_method.cpp): kEverySample, each by the careful
// traversal; kFilterPass, each by the float filter alone (filterVerdict()), those it cannot decide
// listed in Careful; kCarefulPass, the listed ones by the careful traversal. The counters count a
// sample's nodes in the pass that decides it.
layout(constant_id = 3) const uint kPass = 0u;
const uint kEverySample = 0u, kFilterPass = 1u, kCarefulPass = 2u;

#define kWorkCountersBinding 8
#include "dpsv_common.glslh"
#include "dpsv_nodes.glslh"
#include "mask_values.glslh"
#include "work_counters.glslh"

// The samples the float filter left to the careful traversal: their pixels (x | y << 16), and the
// work groups of 64 that take them (a VkDispatchIndirectCommand).
layout(set = 0, binding = 10, std430) buffer Careful {
  uint carefulCount;
  uint carefulGroups[3];  // not a uvec3, which std430 aligns to 16 bytes
  uint carefulPixels[];
};

// Children of a node, in their order: an edge node's intersection child (0), outside child (1)
// and inside node (2); a capping node's front child (0).
const uint kNoChild = 3u;

vec4 position;        // the G-buffer's: the float point and its error
uint ownTriangle;     // the sample's
vec3 boxLo, boxHi;    // sampleBounds()
float sampleDepth;    // sampleLightDepth(): at least the exact sample's lightDepth()
float nearestDepth;   // at most the exact sample's lightDepth(), 0 where not known
uint enteredNodes;  // kCountWork, per sample

// Node `node`'s plane and its bound, from texels 1 and 0.
vec4 nodePlane(uint node) { return uintBitsToFloat(imageLoad(nodes, nodeTexel(node, 1u))); }
float nodeBound(uint node) { return uintBitsToFloat(imageLoad(nodes, nodeTexel(node, 0u)).y); }

// A node as the traversal reads it (dpsv_nodes.glslh).
struct Node {
  uint id;
  bool edgesInside;  // the box is surely inside the planes of the edge nodes before it (kEdgesInside)
  vec4 plane;
  float bound;
  uvec2 range;  // an edge node's crossing range (-low, high bits); a capping node's rewound in x
  float depth;  // the least lightDepth() under it
  uvec2 children;
  uint above, kind;  // the node above it and the kind of child this is of it
};

// Only the depth, bound and children of `id` until loadNode(); a node's texels are read once per
// visit.
Node nodeDepth(uint id) {
  Node n;
  n.id = id;
  n.edgesInside = false;
  uvec4 t0 = imageLoad(nodes, nodeTexel(id, 0u));
  n.depth = uintBitsToFloat(t0.x);
  n.bound = uintBitsToFloat(t0.y);
  n.children = t0.zw;
  return n;
}
void loadNode(inout Node n) {
  n.plane = nodePlane(n.id);
  uvec4 t2 = imageLoad(nodes, nodeTexel(n.id, 2u));
  n.range = t2.xy;
  n.above = t2.z;
  n.kind = t2.w;
}
Node nodeAt(uint id) {
  Node n = nodeDepth(id);
  loadNode(n);
  return n;
}

// Whether the sample's ray, at plane values within [low, high], may cross edge node n's plane
// within the crossing range of its intersection child: the quotients by the sample's depth, whose
// exact value lies in [nearestDepth, sampleDepth] (1e-4: the rounding of the quotients).
bool crossesWithin(uvec2 range, float low, float high) {
  bool point = pc.light.w != 0.0;
  if (point && !(nearestDepth > 0.0)) return true;
  float near = point ? nearestDepth : 1.0, far = point ? sampleDepth : 1.0;
  low = low < 0.0 ? low / near : low / far;
  high = high > 0.0 ? high / near : high / far;
  low -= 1e-4 * abs(low);
  high += 1e-4 * abs(high);
  return !(high < -uintBitsToFloat(range.x) || low > uintBitsToFloat(range.y));
}

// Bit kSurelyInside of visitedKinds(): the box is beyond the bound inside the edge node's plane.
const uint kSurelyInside = 8u;

// The kinds of the children of loaded node n that the sample visits, bit c for kind c, and for an
// edge node kSurelyInside.
uint visitedKinds(Node n) {
  if (n.id % kNodesPerRecord == 3u) return n.children.x != kEmpty ? 1u : 0u;
  float low = planeValue(n.plane, lowCorner(n.plane, boxLo, boxHi));
  float high = planeValue(n.plane, highCorner(n.plane, boxLo, boxHi));
  uint kinds = (high < -n.bound ? 0u : 4u) | (low > n.bound ? kSurelyInside : 0u);
  if (!(low > n.bound) && n.children.y != kEmpty) kinds |= 2u;
  if (n.children.x != kEmpty && crossesWithin(n.range, low - n.bound, high + n.bound)) kinds |= 1u;
  return kinds;
}

// Child `kind` of loaded node n.
uint childOf(Node n, uint kind) { return kind == 2u ? n.id + 1u : n.children[kind]; }

// A stack entry: a node, and kEdgesInside where the box is surely inside the planes of the edge
// nodes of its triangle before it (vacuous for the first). Node indices are below 2^27: the tree
// of 128 bytes a triangle fits one storage buffer (dpsv_method.cpp).
const uint kEdgesInside = 0x80000000u;

// The entry of child `kind` of loaded node n, whose visitedKinds() are `kinds`.
uint childEntry(Node n, uint kind, uint kinds) {
  bool inside = kind != 2u || (n.edgesInside && (kinds & kSurelyInside) != 0u);
  return childOf(n, kind) | (inside ? kEdgesInside : 0u);
}

// The node of stack entry `entry`, its depth loaded.
Node entryDepth(uint entry) {
  Node n = nodeDepth(entry & ~kEdgesInside);
  n.edgesInside = (entry & kEdgesInside) != 0u;
  return n;
}

// Whether the box is surely inside the planes of the edge nodes of node id's triangle before it,
// from their texels: where the way down did not record it.
bool edgesInsideBefore(uint id) {
  bool inside = true;
  for (uint edge = id - id % kNodesPerRecord; edge < id; ++edge) {
    vec4 plane = nodePlane(edge);
    inside = inside && planeValue(plane, lowCorner(plane, boxLo, boxHi)) > nodeBound(edge);
  }
  return inside;
}

// The first child of loaded node n of kind `from` or later that the sample visits: its node, and
// its kind in `kind`; kEmpty if none.
uint childFrom(Node n, uint from, out uint kind) {
  uint kinds = (visitedKinds(n) & 7u) >> from;
  kind = kinds == 0u ? kNoChild : from + uint(findLSB(kinds));
  return kinds == 0u ? kEmpty : childOf(n, kind);
}

bool skipped(Node n) { return sampleDepth < n.depth; }

// shadowFrustum()'s frustum of capping node `cap`'s triangle: its plane and those of the edge
// nodes before it.
Frustum frustumAt(Node cap) {
  Frustum f;
  f.planes[0] = cap.plane;
  f.outer[0] = cap.bound;
  for (uint k = 0u; k < 3u; ++k) {
    uint edge = cap.id - 3u + k;
    f.planes[k + 1u] = nodePlane(edge);
    f.outer[k + 1u] = nodeBound(edge);
  }
  uint rewound = cap.range.x;
  f.side = rewound == 2u ? kOrientationUnknown : (rewound == 1u ? -1 : 1);
  return f;
}

// classifyBounds() of loaded capping node `cap`'s frustum, which the traversal reached, for the box.
uint cappingBounds(Node cap) {
  if (planeValue(cap.plane, highCorner(cap.plane, boxLo, boxHi)) < -cap.bound) return kOutside;
  return cap.edgesInside && planeValue(cap.plane, lowCorner(cap.plane, boxLo, boxHi)) > cap.bound ? kInside : kStraddles;
}

// The triangles waiting for their exact decisions: per entry kPendingEntry t + BuildState.rewound.
const int kPendingSize = 4;
const uint kPendingEntry = 4u;

// The combined sampleDecision() of the first `count` waiting triangles.
uint pendingVerdict(uint pending[kPendingSize], int count) {
  SampleView view = sampleView(position, ownTriangle);
  uint verdict = kLit;
  for (int i = 0; i < count && verdict != kShadow; ++i) {
    uint rewound = pending[i] % kPendingEntry;
    int side = rewound == 2u ? kOrientationUnknown : (rewound == 1u ? -1 : 1);
    verdict = combined(verdict, sampleDecision(view, pending[i] / kPendingEntry, side));
  }
  return verdict;
}

// At loaded capping node `cap`, which the traversal reached: whether the triangle shadows the
// sample for sure; where it may, it waits in `pending`, and the waiting ones are decided once the
// list is full (whether they shadow it then, `verdict` their combined decision otherwise).
bool cappedShadow(Node cap, inout uint pending[kPendingSize], inout int waiting, inout uint verdict) {
  uint side = cappingBounds(cap);
  if (side == kInside) return true;
  uint t = cap.id / kNodesPerRecord;
  if (side == kStraddles && t != ownTriangle) {
    pending[waiting++] = kPendingEntry * t + cap.range.x;
    if (waiting == kPendingSize) {
      verdict = combined(verdict, pendingVerdict(pending, waiting));
      if (verdict == kShadow) return true;
      waiting = 0;
    }
  }
  return false;
}

// The most entries a record's visit pushes: two children of each edge node and the capping
// node's front child.
const int kRecordChildren = 7;

// Whether a triangle of the subtree of node `local`, which the sample visits, shadows it (kShadow),
// else may (kDoubt): the sample alone.
uint verdictUnder(uint local) {
  uint verdict = kLit;
  uint stack[kStackSize > 0 ? kStackSize : 1];
  int top = 0;
  uint pending[kPendingSize];
  int waiting = 0;
  Node node = nodeDepth(local);
  node.edgesInside = edgesInsideBefore(local);
  bool entering = true;
  while (true) {
    if (entering && node.id % kNodesPerRecord == 0u && kStackSize - top >= kRecordChildren) {
      // A triangle's record in one visit: its edge nodes and capping node in turn, each one's
      // other children onto the stack and its inside node taken at once. Node by node, the
      // inside node went onto the stack last and came off it first, so the stack gets the same
      // entries in the same order: the same visits, the same verdict.
      entering = false;
      Node inner = node;
      for (uint k = 0u; k < kNodesPerRecord; ++k) {
        if (kCountWork) ++enteredNodes;
        if (skipped(inner)) break;
        loadNode(inner);
        if (k == 3u && cappedShadow(inner, pending, waiting, verdict)) return kShadow;
        uint kinds = visitedKinds(inner);
        for (uint c = 0u; c < 2u; ++c)
          if ((kinds & (1u << c)) != 0u) stack[top++] = childEntry(inner, c, kinds);
        if ((kinds & 4u) == 0u) break;
        inner = entryDepth(childEntry(inner, 2u, kinds));
      }
      if (node.id != local) loadNode(node);  // for the climb
    } else if (entering) {
      entering = false;
      if (kCountWork) ++enteredNodes;
      if (!skipped(node)) {
        loadNode(node);
        if (node.id % kNodesPerRecord == 3u && cappedShadow(node, pending, waiting, verdict)) return kShadow;
        uint kinds = visitedKinds(node);
        if ((kinds & 7u) != 0u) {
          // Hand the children to the stack where they all fit, else go down the first.
          if (bitCount(kinds & 7u) > kStackSize - top) {
            node = entryDepth(childEntry(node, uint(findLSB(kinds)), kinds));
            entering = true;
            continue;
          }
          // The inside node last, done first: a sample inside the triangle's frustum reaches its
          // capping decision soonest.
          for (uint c = 0u; c < 3u; ++c)
            if ((kinds & (1u << c)) != 0u) stack[top++] = childEntry(node, c, kinds);
        }
      } else
        loadNode(node);  // for the climb
    }
    // Done with `node`'s subtree: the next one on the stack, or up to the parent's next child.
    if (node.id == local) {
      if (top == 0) break;
      node = entryDepth(stack[--top]);
      local = node.id;
      entering = true;
      continue;
    }
    Node above = nodeAt(node.above);
    uint kind;
    uint next = childFrom(above, node.kind + 1u, kind);
    if (next != kEmpty) {
      node = nodeDepth(next);
      node.edgesInside = kind != 2u || edgesInsideBefore(next);
      entering = true;
    } else
      node = above;
  }
  return combined(verdict, pendingVerdict(pending, waiting));
}

// Whether any invocation of the subgroup here has b.
bool anyHere(bool b) { return subgroupBallot(b) != uvec4(0u); }

// verdictUnder(the root) for every invocation of the subgroup, `has`: it has a sample. The
// subgroup takes the nodes one at a time from one stack, each node visited by the samples that
// visit it alone (bit i of `wants`: the sample visits stack entry i) and skipped where none does;
// the children go on the stack where some sample visits them. Where they do not fit, each sample
// does its part of their subtrees alone. The nodes each sample decides are those of
// verdictUnder, so the verdict is the same.
uint coherentVerdict(bool has) {
  uint stack[kStackSize > 0 ? kStackSize : 1];
  uint wants[kStackSize > 32 ? (kStackSize + 31) / 32 : 1];
  uint root = tree[pc.triangleCount].slots[0];
  if (root == kEmpty) return kLit;
  stack[0] = kNodesPerRecord * root;
  wants[0] = has ? 1u : 0u;
  int top = 1;
  uint verdict = kLit;
  SampleView view = sampleView(position, ownTriangle);
  while (top > 0) {
    --top;
    Node node = nodeDepth(subgroupBroadcastFirst(stack[top]));
    bool dark = verdict == kShadow;
    bool enters = !dark && (wants[top / 32] & (1u << (top % 32))) != 0u;
    if (kCountWork && enters) ++enteredNodes;
    bool visits = enters && !skipped(node);
    if (!anyHere(visits)) continue;
    loadNode(node);
    if (node.id % kNodesPerRecord == 3u) {
      // frustumDecision(), its per-sample decision branched over where no sample needs it.
      Frustum f = frustumAt(node);
      uint side = visits ? classifyBounds(f, boxLo, boxHi) : kOutside;
      bool test = side == kStraddles;
      if (side == kInside) verdict = kShadow;
      if (anyHere(test) && test) verdict = combined(verdict, sampleDecision(view, node.id / kNodesPerRecord, f.side));
      dark = verdict == kShadow;
      if (!anyHere(has && !dark)) return verdict;
      visits = visits && !dark;
    }
    uint kinds = visits ? visitedKinds(node) & 7u : 0u;
    uint some = 0u;  // kinds some sample visits
    for (uint c = 0u; c < 3u; ++c)
      if (anyHere((kinds & (1u << c)) != 0u)) some |= 1u << c;
    if (bitCount(some) > kStackSize - top) {
      // One call in a loop of unknown count: not unrolled into three copies of verdictUnder.
      for (uint left = kinds; left != 0u && verdict != kShadow; left &= left - 1u)
        verdict = combined(verdict, verdictUnder(childOf(node, uint(findLSB(left)))));
      continue;
    }
    for (uint c = 0u; c < 3u; ++c) {  // in verdictUnder's order
      if ((some & (1u << c)) == 0u) continue;
      stack[top] = childOf(node, c);
      uint bit = 1u << (top % 32);
      wants[top / 32] = (kinds & (1u << c)) != 0u ? wants[top / 32] | bit : wants[top / 32] & ~bit;
      ++top;
    }
  }
  return verdict;
}

// filterVerdict(): the sample is shadowed, lit, or left to the careful traversal.
const uint kFilterCareful = 3u;

// The careful traversal's stack traversal (verdictUnder() from the root) with its float tests
// alone: it visits the same nodes in the same order and stops at the first triangle whose frustum
// holds the box. A triangle the box straddles (not the sample's own) would wait for its exact
// decision there; here it leaves the sample to the careful traversal, unless one met later holds
// the box (shadowed either way; with kCountWork left to it too, whose count may stop sooner). So
// does a record entered without room on the stack for its children, where the careful traversal
// would go on stacklessly.
uint filterVerdict() {
  uint stack[kStackSize + 1];  // one more: a node writes two entries, the second unused where it pushes one
  int top = 0;
  uint root = tree[pc.triangleCount].slots[0];
  if (root == kEmpty) return kLit;
  uint id = kNodesPerRecord * root;
  bool edgesInside = true;  // vacuous at a record's first edge node
  bool doubt = false;
  // A node an iteration, so that the lanes of a SIMD group at nodes of different records load
  // their texels together. The entries a node pushes are written at one place, unused ones too:
  // lavapipe writes an array's entry lane by lane, each behind a test of the lane's mask.
  while (true) {
    uint k = id % kNodesPerRecord;
    if (k == 0u && top > kStackSize - kRecordChildren) return kFilterCareful;
    if (kCountWork) ++enteredNodes;
    uvec4 t0 = imageLoad(nodes, nodeTexel(id, 0u));
    bool inside = false;  // goes on to the record's next node
    uvec2 pushed = uvec2(kEmpty);  // the entries it pushes, in their order
    int pushes = 0;
    if (!(sampleDepth < uintBitsToFloat(t0.x))) {
      vec4 plane = nodePlane(id);
      float bound = uintBitsToFloat(t0.y);
      uvec2 children = t0.zw;
      float low = planeValue(plane, lowCorner(plane, boxLo, boxHi));
      float high = planeValue(plane, highCorner(plane, boxLo, boxHi));
      if (k == 3u) {
        if (!(high < -bound)) {
          if (edgesInside && low > bound) {
            if (kCountWork && doubt) return kFilterCareful;
            return kShadow;
          }
          if (id / kNodesPerRecord != ownTriangle) doubt = true;
        }
        pushed.x = children.x;
        pushes = children.x != kEmpty ? 1 : 0;
      } else {
        bool crossing = children.x != kEmpty &&
                        crossesWithin(imageLoad(nodes, nodeTexel(id, 2u)).xy, low - bound, high + bound);
        bool outside = !(low > bound) && children.y != kEmpty;
        pushed = uvec2(crossing ? children.x : children.y, children.y);
        pushes = (crossing ? 1 : 0) + (outside ? 1 : 0);
        inside = !(high < -bound);
        edgesInside = edgesInside && low > bound;
      }
    }
    stack[top] = pushed.x;
    stack[top + 1] = pushed.y;
    top += pushes;
    if (inside) {
      ++id;
      continue;
    }
    if (top == 0) break;
    id = stack[--top];
    edgesInside = true;
  }
  return doubt ? kFilterCareful : kLit;
}

// Whether the sample, whose error is unknown (delta above 3.4e38, infinite or NaN), is in doubt by
// the root's triangle `root`, without a traversal. Its box is infinite and nothing is skipped by
// depth, so every traversal reaches the root's capping node and every other one (on Sponza at
// 1280x720 each of the whole tree's 66,454 triangles, for a few such samples a frame); its exact
// decisions are all structural (segment_decision.glslh: without delta no corner of O is certainly
// inside it, so a condition's sign is known only where its plane holds O's three corners, 0
// there): no triangle shadows it, and one whose plane misses a corner of O leaves it in doubt. A
// corner of O (a scene vertex, in the bounds' region) beyond the bound of the root's capping
// plane is off that plane (so the root is not O).
bool unknownSampleInDoubt(uint root) {
  uint cap = kNodesPerRecord * root + 3u;
  vec4 plane = nodePlane(cap);
  float bound = nodeBound(cap);
  bool off = false;
  for (uint k = 0u; k < 3u; ++k) off = off || abs(planeValue(plane, corner(ownTriangle, k))) > bound;
  return off;
}

// The pixel of this invocation: a work group takes an 8x8 tile, its invocations in Morton order,
// so that a subgroup of any power-of-two width up to 64 takes a compact block (8 lanes: 4x2),
// whose samples visit more of the same nodes than a row's.
ivec2 tilePixel() {
  uint i = gl_LocalInvocationIndex;
  uvec2 inTile = uvec2((i & 1u) | ((i >> 1u) & 2u) | ((i >> 2u) & 4u), ((i >> 1u) & 1u) | ((i >> 2u) & 2u) | ((i >> 3u) & 4u));
  return ivec2(8u * gl_WorkGroupID.xy + inTile);
}

// The sample at `pixel`: its position and the bounds the traversal tests.
void loadSample(ivec2 pixel, uint own) {
  position = imageLoad(positions, pixel);
  ownTriangle = own;
  sampleBounds(position, boxLo, boxHi);
  sampleDepth = sampleLightDepth(position);
  float move = 1.74 * position.w * (pc.light.w != 0.0 ? pc.light.w : 1.0);
  nearestDepth = position.w <= 3.4e38 ? lightDepth(position.xyz) - move - pc.depthMargin : 0.0;
}

// Lists the samples `careful` for the careful pass, a subgroup's at once: its work groups of 64
// grow with the list, up to pc.maxGroups (the groups then stride over it).
void listCareful(bool careful, ivec2 pixel) {
  uvec4 ballot = subgroupBallot(careful);
  uint total = subgroupBallotBitCount(ballot);
  if (total == 0u) return;
  uint first = 0u;
  if (subgroupElect()) {
    first = atomicAdd(carefulCount, total);
    atomicMax(carefulGroups[0], min((first + total + 63u) / 64u, pc.maxGroups));
    carefulGroups[1] = 1u;
    carefulGroups[2] = 1u;
  }
  first = subgroupBroadcastFirst(first);
  if (careful) carefulPixels[first + subgroupBallotExclusiveBitCount(ballot)] = uint(pixel.x) | uint(pixel.y) << 16u;
}

// The sample at `pixel` decided by this pass and its mask written; `inside`: the pixel is in the
// image.
void decide(ivec2 pixel, bool inside) {
  enteredNodes = 0u;
  uint own = inside ? imageLoad(triangles, pixel).r : kNoHit;
  bool has = own != kNoHit;
  if (has) loadSample(pixel, own);
  uint verdict = kLit;
  uint root = tree[pc.triangleCount].slots[0];
  bool doubted = has && !(position.w <= 3.4e38) && root != kEmpty && unknownSampleInDoubt(root);
  bool traverses = has && !doubted;
  if (kPass == kFilterPass) {
    if (traverses) verdict = filterVerdict();
  } else if (kCoherent && kStackSize > 0)
    verdict = coherentVerdict(traverses);
  else if (traverses && root != kEmpty)
    verdict = verdictUnder(kNodesPerRecord * root);
  if (doubted) verdict = kDoubt;
  bool careful = verdict == kFilterCareful;
  if (kPass == kFilterPass) listCareful(careful, pixel);
  if (kCountWork && has && !careful) {
    countWork(kSamplesSum, 1u);
    countWork(kNodesSum, enteredNodes);
    countSampleWork(kWorkSums, 0u, enteredNodes);
  }
  if (inside && !careful)
    imageStore(mask, ivec3(pixel, pc.maskLayer),
               vec4(verdict == kShadow ? kMaskShadow : (verdict == kDoubt ? kMaskDoubt : kMaskLit)));
}

// The careful pass strides over its list (at most pc.maxGroups work groups, listCareful()), the
// others take their pixel; one call of decide(), which lavapipe would compile once per call.
void main() {
  bool listed = kPass == kCarefulPass;
  uint end = listed ? carefulCount : 1u;
  uint stride = listed ? gl_NumWorkGroups.x * gl_WorkGroupSize.x : 1u;
  for (uint i = listed ? gl_GlobalInvocationID.x : 0u; i < end; i += stride) {
    uint at = listed ? carefulPixels[i] : 0u;
    ivec2 pixel = listed ? ivec2(at & 0xffffu, at >> 16u) : tilePixel();
    decide(pixel, listed || all(lessThan(uvec2(pixel), pc.size)));
  }
}

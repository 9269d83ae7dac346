#version 460
// Ch. 6.3: the light cap comes in the same draw as the sides, so it cannot get the cap depth
// bias; its fragments are pushed to the far end (depth 0, reversed) so that they always fail
// the depth test, as a biased cap on its own surface does (z-fail counts it, z-pass never).
layout(location = 0) noperspective in float atInfinity;

void main() { gl_FragDepth = atInfinity <= 0.0 ? 0.0 : gl_FragCoord.z; }

#version 330 core
// Relief mapping (Policarpo, Oliveira & Comba 2005): a coarse linear search finds the first
// layer under the depth map, then a binary search between it and the layer before halves the
// interval `refine` times to the intersection.
#include "bump_lighting.glsl"
#include "tangent_space.glsl"
#include "layer_march.glsl"

uniform int refineSteps;
uniform bool selfShadowOn;
out vec4 fragColour;

void main() {
    SurfacePixel s = surfacePixel();
    vec2 dx = dFdx(s.st), dy = dFdy(s.st);
    vec2 shift = -depthScale * s.Vt.xy / max(s.Vt.z, 1e-4);
    int layers = layerCount(s.N, s.V, shift, dx, dy);
    RayHit hit = linearSearch(s.st, shift, layers, dx, dy);
    vec2 above = hit.previousSt, below = hit.st;
    float aboveDepth = hit.previousDepth, belowDepth = hit.depth;
    for (int i = 0; i < 16; ++i) {
        if (i >= refineSteps) break;
        vec2 mid = 0.5 * (above + below);
        float midDepth = 0.5 * (aboveDepth + belowDepth);
        if (depthAt(mid, dx, dy) <= midDepth) {
            below = mid;
            belowDepth = midDepth;
        } else {
            above = mid;
            aboveDepth = midDepth;
        }
    }
    vec3 n = mapNormal(below, dx, dy);
    vec3 Nb = bumpedNormal(s, n);
    float shadow = selfShadowOn ? selfShadow(below, belowDepth, s.Lt, layers, dx, dy) : 1.0;
    vec3 colour = bumpedColour(s.N, Nb, s.L, s.V, s.d, shadow);
    fragColour = debugOrShaded(colour, Nb, s.L, BumpDebug(s.Lt, n, below - s.st, hit.layers + float(refineSteps)));
}

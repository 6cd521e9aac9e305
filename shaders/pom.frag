#version 330 core
// Parallax occlusion mapping (Tatarchuk 2006): steep parallax with the layer count chosen by the
// view angle (few layers looking straight on, many at grazing angles) and capped at the pixels
// the offset crosses on screen (layer_march.glsl), then the crossing point interpolated linearly
// between the last layer above the depth map and the first one below it.
#include "bump_lighting.glsl"
#include "tangent_space.glsl"
#include "layer_march.glsl"

uniform bool selfShadowOn;
out vec4 fragColour;

void main() {
    SurfacePixel s = surfacePixel();
    vec2 dx = dFdx(s.st), dy = dFdy(s.st);
    vec2 shift = -depthScale * s.Vt.xy / max(s.Vt.z, 1e-4);
    int layers = layerCount(s.N, s.V, shift, dx, dy);
    RayHit hit = linearSearch(s.st, shift, layers, dx, dy);
    // Where the ray crosses the map between the two layers, the map taken as linear there. Both
    // map depths were read by the search: no texture read more.
    float after = hit.mapDepth - hit.depth;                  // <= 0: map above the ray
    float before = hit.previousMapDepth - hit.previousDepth; // >= 0: map below the ray
    float w = before - after > 1e-6 ? before / (before - after) : 1.0;
    vec2 st = mix(hit.previousSt, hit.st, w);
    float depth = mix(hit.previousDepth, hit.depth, w);
    vec3 n = mapNormal(st, dx, dy);
    vec3 Nb = bumpedNormal(s, n);
    float shadow = selfShadowOn ? selfShadow(st, depth, s.Lt, layers, dx, dy) : 1.0;
    vec3 colour = bumpedColour(s.N, Nb, s.L, s.V, s.d, shadow);
    fragColour = debugOrShaded(colour, Nb, s.L, BumpDebug(s.Lt, n, st - s.st, hit.layers));
}

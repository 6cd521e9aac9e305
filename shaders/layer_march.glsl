// Marching the view ray through the depth map in layers (steep parallax, POM, relief), and
// back toward the light for self-shadowing. Every loop has a constant bound, and every texture
// read inside one uses the gradients taken before it (explicit derivatives are valid in
// non-uniform control flow; implicit ones are not).

const int kLayerLimit = 256;

uniform int minLayers;
uniform float pixelsPerLayer;

// How many layers POM and relief march. Tatarchuk (2006) picks them by the view angle: few looking
// straight on, many at grazing angles. But a layer step shorter than a pixel on screen changes no
// pixel, so the count is also capped at the pixels the whole offset crosses (one layer per
// `pixelsPerLayer` of them; 0 turns the cap off). The pixels crossed are the offset `shift`
// carried back to the screen through the inverse of the pixel's st Jacobian [dx dy]. Far away or
// looking straight on, the offset is a pixel or two long and two layers do.
int layerCount(vec3 N, vec3 V, vec2 shift, vec2 dx, vec2 dy) {
    int byAngle = int(mix(float(maxLayers), float(minLayers), clamp(dot(N, V), 0.0, 1.0)));
    float det = dx.x * dy.y - dx.y * dy.x;
    if (pixelsPerLayer <= 0.0 || abs(det) < 1e-12) return byAngle;
    vec2 pixels = vec2(dy.y * shift.x - dy.x * shift.y, dx.x * shift.y - dx.y * shift.x) / det;
    int byFootprint = max(int(ceil(length(pixels) / pixelsPerLayer)), 2);
    return min(byAngle, byFootprint);
}

struct RayHit {
    vec2 st;            // where the ray first passes under the depth map
    float depth;        // the ray's depth there
    float mapDepth;     // the depth map there (already read: POM needs it again)
    vec2 previousSt;    // the layer before, still above the map
    float previousDepth;
    float previousMapDepth;
    float layers;       // layers marched
};

// From the top (depth 0) down in `layers` equal steps. `shift` is how far the texture
// coordinates move over the full depth 1: −s·V.xy / V.z.
RayHit linearSearch(vec2 st, vec2 shift, int layers, vec2 dx, vec2 dy) {
    float step = 1.0 / float(layers);
    float mapDepth = depthAt(st, dx, dy);
    RayHit h = RayHit(st, 0.0, mapDepth, st, 0.0, mapDepth, 0.0);
    for (int i = 0; i < kLayerLimit; ++i) {
        if (i >= layers || h.depth >= h.mapDepth) break;
        h.previousSt = h.st;
        h.previousDepth = h.depth;
        h.previousMapDepth = h.mapDepth;
        h.st += shift * step;
        h.depth += step;
        h.layers += 1.0;
        h.mapDepth = depthAt(h.st, dx, dy);
    }
    return h;
}

// Self-shadowing (McGuire & McGuire 2005): from the point the view ray found, walk up toward
// the light; if the depth map rises above that ray anywhere, the point is in shadow.
float selfShadow(vec2 st, float depth, vec3 Lt, int layers, vec2 dx, vec2 dy) {
    if (Lt.z <= 0.0) return 0.0;  // the light is below this surface
    if (depth <= 0.0) return 1.0;
    int steps = max(int(float(layers) * depth), 1);
    float step = depth / float(steps);
    vec2 shift = depthScale * Lt.xy / Lt.z * step;
    float rayDepth = depth;
    for (int i = 0; i < kLayerLimit; ++i) {
        if (i >= steps) break;
        st += shift;
        rayDepth -= step;
        if (depthAt(st, dx, dy) < rayDepth - 0.5 * step) return 0.0;
    }
    return 1.0;
}

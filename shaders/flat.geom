#version 330 core
// Constant (flat) shading: one normal per triangle, the face normal, and the lighting model
// evaluated once, at the triangle's centroid, so the whole face gets one colour.
#include "phong_model.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in vec3 vPosition[];
in vec3 vNormal[];

flat out vec3 faceColour;

void main() {
    vec3 P = (vPosition[0] + vPosition[1] + vPosition[2]) / 3.0;
    vec3 N = normalize(cross(vPosition[1] - vPosition[0], vPosition[2] - vPosition[0]));
    if (dot(N, vNormal[0] + vNormal[1] + vNormal[2]) < 0.0) N = -N;  // agree with the surface
    if (dot(N, toViewer(P)) < 0.0) N = -N;  // the inside of the teapot, seen through its opening
    vec3 colour = sumOf(phongTerms(N, toLight(P), toViewer(P), distance(lightPosition, P)));
    for (int i = 0; i < 3; ++i) {
        faceColour = colour;
        gl_Position = gl_in[i].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}

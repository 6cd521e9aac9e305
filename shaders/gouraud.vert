#version 330 core
// Gouraud shading: the lighting model is evaluated once per vertex and the colours are
// interpolated across the triangle, so a highlight that falls between vertices is lost.
#include "phong_model.glsl"

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 model;
uniform mat3 normalMatrix;
uniform mat4 viewProjection;

// Both sides: which one a pixel shows is known only after rasterisation (gl_FrontFacing),
// and the inside of the teapot, seen through its opening, is lit from the inside.
out vec3 vFrontColour;
out vec3 vBackColour;

void main() {
    vec3 P = (model * vec4(aPosition, 1.0)).xyz;
    vec3 N = normalize(normalMatrix * aNormal);
    vFrontColour = sumOf(phongTerms(N, toLight(P), toViewer(P), distance(lightPosition, P)));
    vBackColour = sumOf(phongTerms(-N, toLight(P), toViewer(P), distance(lightPosition, P)));
    gl_Position = viewProjection * vec4(P, 1.0);
}

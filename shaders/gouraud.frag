#version 330 core
in vec3 vFrontColour;
in vec3 vBackColour;
out vec4 fragColour;

void main() { fragColour = vec4(gl_FrontFacing ? vFrontColour : vBackColour, 1.0); }

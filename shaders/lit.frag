#version 330 core
// lit: the face's colour, lit once per face in lit.vert.

flat in vec4 vColor;

out vec4 fragColor;

void main() {
    fragColor = vColor;
}

#version 460
// Z-pass's count of the camera for the float counter: 1 per instance of the full-screen triangle.
layout(location = 0) out float volumeCount;

void main() { volumeCount = 1.0; }

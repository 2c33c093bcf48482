#pragma once
// OpenGL 3.3 core functions, declared by Mesa's glcorearb.h and resolved by linking libGL (no
// loader library), and GLFW without its own GL header.

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

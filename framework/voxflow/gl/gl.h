#pragma once
// The one header through which the framework sees the OpenGL API.
//
// No function loader is needed: with GL_GLEXT_PROTOTYPES (which the framework
// target defines publicly) glcorearb.h declares every core function up to
// 4.6, and glvnd's libOpenGL.so (OpenGL::OpenGL) exports all of them and
// forwards each call to the driver of the context current on the calling
// thread. A call made with no current context does nothing.
//
// glcorearb.h and GL/gl.h must not both be included in one file: code that
// also uses GLFW defines GLFW_INCLUDE_NONE before including GLFW/glfw3.h.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>

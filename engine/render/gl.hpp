// The one way render code reaches GL: glad's generated 3.3 core loader (function pointers filled from the
// current context's get-proc function). Never include GL/gl.h or GL/osmesa.h next to this.
#pragma once

#include <glad/gl.h>

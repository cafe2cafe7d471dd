#pragma once
// OSMesa backend of GlContext: a GL 3.3 core context on gallium llvmpipe (Mesa 22.3 gives 4.5).

#include <memory>

#include "render/gl_context.h"
#include "soccer/result.h"

namespace scorpius::render {

// Sets GALLIUM_DRIVER=llvmpipe unless it already names llvmpipe or softpipe (any other value
// crashes inside Mesa 22.3), and LP_NUM_THREADS=0 when unset: the frame is bound by the
// calling thread, and 0 measured fastest next to a PNG encoder thread (rendering-stack.md 2).
// Both are read once, at the first context creation, so call this before it.
void prepareMesaEnvironment();

// Creates an OSMesa context whose default framebuffer has the given size and makes it current.
// Renderers draw into FBOs of their own size, so a small default framebuffer saves memory.
Result<std::unique_ptr<GlContext>> createOsMesaContext(int width, int height);

}  // namespace scorpius::render

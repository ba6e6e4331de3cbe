#pragma once
// The one type every context hands out: how to find a GL function by name.
// Free of GL types, so GL/osmesa.h and the ImGui loader never meet in one TU.
namespace lfgl {

using GlProc = void (*)();
using GetProcAddressFn = GlProc (*)(const char* name);

}  // namespace lfgl

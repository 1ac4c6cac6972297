//! WebAssembly bindings of ballcurve (work in progress).

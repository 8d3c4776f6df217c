#pragma once

namespace ssosil_learning {

// Makes glibc keep freed heap memory in the process instead of handing it back to the kernel.
// A training or inference step allocates and frees the same tensor buffers (hundreds of KB
// to tens of MB) every step; by default glibc serves them with mmap or trims them off the
// heap, so every step faults them in again, page by page (about 10,000 faults per pinpad
// training step, each costing microseconds, far more in a VM). Afterwards the process keeps
// its peak heap resident. Process-wide and idempotent; allocations above 32 MiB (datasets)
// still get their own mapping.
void keepFreedHeapMemory();

}  // namespace ssosil_learning

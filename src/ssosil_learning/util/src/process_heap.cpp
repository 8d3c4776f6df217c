#include "ssosil_learning/util/process_heap.h"

#include <malloc.h>

namespace ssosil_learning {

void keepFreedHeapMemory() {
  // Fixing the mmap threshold also stops glibc's dynamic threshold; 32 MiB is the largest
  // it accepts on 64-bit. Without the trim threshold the top of the heap would still be
  // returned after each step.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace ssosil_learning

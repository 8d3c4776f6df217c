// keepFreedHeapMemory: a block of a training step's size comes from the heap, not its own
// mapping, and stays with the process after free. A fresh process (this test binary) starts
// with glibc's defaults (128 KiB mmap threshold), under which the block would be mapped.
#include <gtest/gtest.h>
#include <malloc.h>

#include <cstdlib>
#include <cstring>

#include "ssosil_learning/util/process_heap.h"

namespace {

// Keeps the compiler from dropping a malloc/free pair whose memory is never read.
void touch(void* p, std::size_t bytes) {
  std::memset(p, 1, bytes);
  asm volatile("" : : "r"(p) : "memory");
}

// AddressSanitizer and ThreadSanitizer replace malloc, so glibc's heap, the subject of this
// test, is not in use.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool GLIBC_MALLOC = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool GLIBC_MALLOC = false;
#else
constexpr bool GLIBC_MALLOC = true;
#endif
#else
constexpr bool GLIBC_MALLOC = true;
#endif

}  // namespace

TEST(ProcessHeap, KeepsFreedStepBuffersInTheProcess) {
  if (!GLIBC_MALLOC) GTEST_SKIP() << "the sanitizer's allocator replaces glibc's heap";
  ssosil_learning::keepFreedHeapMemory();
  constexpr std::size_t BYTES = std::size_t(16) << 20;  // below the 32 MiB threshold
  const struct mallinfo2 before = mallinfo2();
  void* p = std::malloc(BYTES);
  ASSERT_NE(p, nullptr);
  touch(p, BYTES);
  const struct mallinfo2 held = mallinfo2();
  EXPECT_EQ(held.hblkhd, before.hblkhd) << "the block got its own mapping";
  EXPECT_GE(held.arena, before.arena + BYTES) << "the block is not on the heap";
  std::free(p);
  const struct mallinfo2 after = mallinfo2();
  EXPECT_GE(after.fordblks, BYTES) << "the freed block went back to the kernel";
  EXPECT_EQ(after.arena, held.arena) << "the heap was trimmed";
}

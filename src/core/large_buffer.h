#pragma once
// Memory for large tables (motion channels, frames). On this kind of VM a first touch of a
// 4 KiB page costs ~13 us, so a fresh 3 MB buffer fills at only ~300 MB/s; transparent huge
// pages (2 MiB, requested with madvise) cut the faults 512-fold.

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>
#include <utility>
#include <vector>

namespace mocapnav::core {

// A std::allocator that backs allocations of 1 MiB or more with 2 MiB-aligned memory
// advised for huge pages; smaller ones come from operator new.
template <typename T>
struct HugePageAllocator {
    using value_type = T;
    static constexpr std::size_t kHugePage = std::size_t{2} << 20;
    static constexpr std::size_t kThreshold = std::size_t{1} << 20;

    HugePageAllocator() = default;
    template <typename U>
    HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        const std::size_t bytes = n * sizeof(T);
        if (bytes < kThreshold) return static_cast<T*>(::operator new(bytes));
        const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
        void* p = std::aligned_alloc(kHugePage, rounded);
        if (!p) throw std::bad_alloc();
        ::madvise(p, rounded, MADV_HUGEPAGE);  // advisory: ignored where THP is off
        return static_cast<T*>(p);
    }
    void deallocate(T* p, std::size_t n) noexcept {
        if (n * sizeof(T) < kThreshold) {
            ::operator delete(p);
        } else {
            std::free(p);
        }
    }
    // Default-initialises on resize(): the buffers are always overwritten, and the kernel
    // hands out zeroed pages anyway.
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args) {
        if constexpr (sizeof...(Args) == 0) {
            ::new (static_cast<void*>(p)) U;
        } else {
            ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
        }
    }
    template <typename U>
    bool operator==(const HugePageAllocator<U>&) const noexcept {
        return true;
    }
};

// A vector of doubles in huge-page-backed memory when large.
using LargeDoubleBuffer = std::vector<double, HugePageAllocator<double>>;

}  // namespace mocapnav::core

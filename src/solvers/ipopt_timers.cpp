// SPDX-License-Identifier: BSD-3-Clause
#include "ipopt_timers.h"

#include <elf.h>
#include <link.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <mutex>
#include <string_view>

namespace mcdpr::detail {
namespace {

thread_local bool t_silenced = false;

int SilencedGetrusage(int who, struct rusage* usage) noexcept {
  if (t_silenced && (who == RUSAGE_SELF || who == RUSAGE_THREAD)) {
    std::memset(usage, 0, sizeof *usage);
    return 0;
  }
  return getrusage(who, usage);
}

// IPOPT's procedure-linkage slot for getrusage: the address its calls jump through.
struct Slot {
  void** address = nullptr;
  bool read_only = false;  // inside the library's RELRO segment (linked with -z now)
};

static_assert(sizeof(ElfW(Rela)) == sizeof(Elf64_Rela), "64-bit ELF relocations");

int FindSlot(dl_phdr_info* info, std::size_t, void* out) {
  if (info->dlpi_name == nullptr ||
      std::string_view(info->dlpi_name).find("libipopt.so") == std::string_view::npos)
    return 0;
  const ElfW(Addr) base = info->dlpi_addr;
  const ElfW(Dyn)* dynamic = nullptr;
  ElfW(Addr) relro_begin = 0, relro_end = 0;
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    if (ph.p_type == PT_DYNAMIC) dynamic = reinterpret_cast<const ElfW(Dyn)*>(base + ph.p_vaddr);
    if (ph.p_type == PT_GNU_RELRO)
      relro_begin = base + ph.p_vaddr, relro_end = relro_begin + ph.p_memsz;
  }
  if (dynamic == nullptr) return 0;
  ElfW(Addr) relocations = 0, symbols = 0, strings = 0;
  std::size_t size = 0;
  for (const ElfW(Dyn)* d = dynamic; d->d_tag != DT_NULL; ++d) {
    if (d->d_tag == DT_JMPREL) relocations = d->d_un.d_ptr;
    if (d->d_tag == DT_PLTRELSZ) size = d->d_un.d_val;
    if (d->d_tag == DT_SYMTAB) symbols = d->d_un.d_ptr;
    if (d->d_tag == DT_STRTAB) strings = d->d_un.d_ptr;
  }
  // glibc's loader stores these as addresses; other loaders leave them relative to the base.
  for (ElfW(Addr) * a : {&relocations, &symbols, &strings}) {
    if (*a != 0 && *a < base) *a += base;
  }
  if (relocations == 0 || symbols == 0 || strings == 0) return 0;
  const auto* rela = reinterpret_cast<const ElfW(Rela)*>(relocations);
  const auto* sym = reinterpret_cast<const ElfW(Sym)*>(symbols);
  const char* str = reinterpret_cast<const char*>(strings);
  for (std::size_t k = 0; k < size / sizeof(ElfW(Rela)); ++k) {
    if (std::strcmp(str + sym[ELF64_R_SYM(rela[k].r_info)].st_name, "getrusage") != 0) continue;
    auto* slot = static_cast<Slot*>(out);
    slot->address = reinterpret_cast<void**>(base + rela[k].r_offset);
    const auto at = reinterpret_cast<ElfW(Addr)>(slot->address);
    slot->read_only = at >= relro_begin && at < relro_end;
    return 1;
  }
  return 0;
}

// Writes `value` into the slot (unprotecting its page for the write when it is read-only).
void Store(const Slot& slot, void* value) {
  if (!slot.read_only) {
    *slot.address = value;
    return;
  }
  const long page = sysconf(_SC_PAGESIZE);
  void* start = reinterpret_cast<void*>(reinterpret_cast<std::uintptr_t>(slot.address) &
                                        ~static_cast<std::uintptr_t>(page - 1));
  if (mprotect(start, page, PROT_READ | PROT_WRITE) != 0) return;
  *slot.address = value;
  mprotect(start, page, PROT_READ);
}

std::mutex g_mutex;
int g_scopes = 0;  // SilencedTimersScope objects alive
Slot g_slot;
void* g_saved = nullptr;  // what the slot held before

}  // namespace

SilencedTimersScope::SilencedTimersScope() : previous_(t_silenced) {
  t_silenced = true;
  const std::lock_guard lock(g_mutex);
  if (g_scopes++ > 0) return;
  if (g_slot.address == nullptr) dl_iterate_phdr(&FindSlot, &g_slot);
  if (g_slot.address == nullptr) return;  // not found: IPOPT times itself, nothing breaks
  g_saved = *g_slot.address;
  Store(g_slot, reinterpret_cast<void*>(&SilencedGetrusage));
}

SilencedTimersScope::~SilencedTimersScope() {
  t_silenced = previous_;
  const std::lock_guard lock(g_mutex);
  if (--g_scopes > 0 || g_slot.address == nullptr) return;
  Store(g_slot, g_saved);
}

bool TimersRedirected() {
  const std::lock_guard lock(g_mutex);
  return g_slot.address != nullptr &&
         *g_slot.address == reinterpret_cast<void*>(&SilencedGetrusage);
}

}  // namespace mcdpr::detail

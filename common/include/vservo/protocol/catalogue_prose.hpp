// The catalogue's prose: the comment of every signal and message. It is for the host, whose DBC
// export (vs-dbc) and docs read it; a controller image never does, and in an image its strings
// would be about 6 KiB of flash. A build that defines VSERVO_CATALOGUE_WITHOUT_PROSE (every
// Cortex-M build: firmware/ports/cortex_m/target_settings.cmake) keeps every comment empty, so the
// literals are never emitted. Names and units stay: they are short, and what a diagnostic prints.
#pragma once

namespace vservo::protocol {

#if defined(VSERVO_CATALOGUE_WITHOUT_PROSE)
inline constexpr bool kCatalogueProse = false;
#else
inline constexpr bool kCatalogueProse = true;
#endif

constexpr const char* prose(const char* text) { return kCatalogueProse ? text : ""; }

}  // namespace vservo::protocol

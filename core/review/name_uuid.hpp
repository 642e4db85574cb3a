#pragma once
// Name-based UUIDs (RFC 4122 section 4.3, version 5: SHA-1) for ids that must come out the
// same every time they are made from the same names: the BCF export's topic, viewpoint and
// comment GUIDs, so a BIM tool updates the topics of a re-export instead of adding new ones.
// Pure functions, any thread.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace sitewalk::core::review {

using Sha1Digest = std::array<std::uint8_t, 20>;
// SHA-1 (FIPS 180-4) of `data`. Used for names only, never for security.
Sha1Digest sha1(std::string_view data);
std::string hexText(const Sha1Digest& digest);  // 40 lower-case hex digits

using UuidBytes = std::array<std::uint8_t, 16>;
// "6ba7b811-9dad-11d1-80b4-00c04fd430c8" (any case) -> its 16 bytes; nullopt when not a UUID.
std::optional<UuidBytes> parseUuid(std::string_view text);
// Lower-case 8-4-4-4-12 hex form.
std::string uuidText(const UuidBytes& uuid);

// RFC 4122 appendix C: the namespace for names that are URLs (or URNs).
inline constexpr std::string_view kUrlNamespace = "6ba7b811-9dad-11d1-80b4-00c04fd430c8";
// The version-5 UUID of `name` in `name_space` (a UUID in text form; it must parse).
std::string uuidV5(std::string_view name_space, std::string_view name);

}  // namespace sitewalk::core::review

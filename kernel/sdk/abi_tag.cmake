# Writes abi_tag.hpp (chord/version.hpp's CHORD_SDK_HASH): the first 16 hex digits of a SHA-256
# over the SDK headers' names and contents. Run at build time whenever a header changes:
#   cmake -DHEADERS="a.hpp;b.hpp" -DTEMPLATE=abi_tag.hpp.in -DOUT=abi_tag.hpp -P abi_tag.cmake
set(text "")
set(headers ${HEADERS})
list(SORT headers)
foreach(header IN LISTS headers)
  file(SHA256 "${header}" hash)
  get_filename_component(name "${header}" NAME)
  string(APPEND text "${name}:${hash}\n")
endforeach()
string(SHA256 all "${text}")
string(SUBSTRING "${all}" 0 16 CHORD_SDK_HASH)
configure_file("${TEMPLATE}" "${OUT}" @ONLY)  # rewritten only when the hash changes

# The link feature NO_AS_NEEDED: a library linked through $<LINK_LIBRARY:NO_AS_NEEDED,lib> stays
# a dependency (DT_NEEDED) of what links it although no symbol of it is referenced. Model
# libraries are used only through the objects that register their models when the library is
# loaded, and Debian's GCC links with --as-needed, which would drop them. Every Shizuku::<name>
# target links its library this way (cmake/ShizukuLibrary.cmake), so no code has to reference a
# library to keep it. Included by the build and by the installed package (ShizukuConfig.cmake),
# so that plugin and application builds against an installed Shizuku link the same way.
if(CMAKE_VERSION VERSION_LESS 3.24)
  message(FATAL_ERROR "Shizuku's CMake package needs CMake 3.24 or newer ($<LINK_LIBRARY>), found ${CMAKE_VERSION}")
endif()
set(CMAKE_LINK_LIBRARY_USING_NO_AS_NEEDED "LINKER:--push-state,--no-as-needed" "<LINK_ITEM>" "LINKER:--pop-state")
set(CMAKE_LINK_LIBRARY_USING_NO_AS_NEEDED_SUPPORTED TRUE)

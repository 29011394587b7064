# shizuku_library(<Name> [DEPENDS ...] [PRIVATE_DEPENDS ...] [NOT_INSTALLED])
# Builds libshizuku<Name>.so from one folder under libraries/: every .cpp in the folder and in its
# subfolders (one subfolder per model), so that a model is added by adding its folder. Exports it
# as Shizuku::<name> and installs its headers under include/shizuku/<folder>/. NOT_INSTALLED: a
# library of the test suite (tests/registration), built the same way but neither installed nor
# exported.
#
# Shizuku::<name> is an interface target that links the library with the NO_AS_NEEDED feature
# (cmake/ShizukuLinkFeature.cmake): whatever links it, in the tree or against the installed
# package, keeps it as a dependency and so gets its models registered when it starts.
include(${CMAKE_CURRENT_LIST_DIR}/ShizukuLinkFeature.cmake)

function(shizuku_library NAME)
  cmake_parse_arguments(ARG "NOT_INSTALLED" "" "DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "shizuku_library(${NAME}): unknown arguments '${ARG_UNPARSED_ARGUMENTS}'. Sources are not "
                        "listed: every .cpp of the folder and its subfolders is compiled (a SOURCES list is no longer read)")
  endif()
  set(target shizuku${NAME})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
  if(NOT sources)
    message(FATAL_ERROR "shizuku_library(${NAME}): no .cpp file in ${CMAKE_CURRENT_SOURCE_DIR} or its subfolders")
  endif()
  add_library(${target} SHARED ${sources})
  string(TOLOWER ${NAME} lower)
  add_library(${target}Linked INTERFACE)
  # $<TARGET_NAME:...> so that the exported packages name it Shizuku::<name>Library.
  target_link_libraries(${target}Linked INTERFACE $<LINK_LIBRARY:NO_AS_NEEDED,$<TARGET_NAME:${target}>>)
  add_library(Shizuku::${lower} ALIAS ${target}Linked)
  # RUNPATH is not inherited: each library must find its own framework dependencies, which are
  # installed next to it.
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${lower}Library INSTALL_RPATH "$ORIGIN")
  set_target_properties(${target}Linked PROPERTIES EXPORT_NAME ${lower})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/libraries>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/shizuku>)
  target_link_libraries(${target} PUBLIC ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
  if(ARG_NOT_INSTALLED)
    return()
  endif()
  install(TARGETS ${target} ${target}Linked EXPORT ShizukuTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  file(GLOB headers RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*.hpp)
  get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  foreach(h ${headers})
    get_filename_component(sub ${h} DIRECTORY)
    install(FILES ${h} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/shizuku/${folder}/${sub})
  endforeach()
endfunction()

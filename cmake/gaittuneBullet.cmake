# Defines gaittune::bullet_float64, Debian's double-precision Bullet (libbullet-dev's *-float64 libraries) with
# BT_USE_DOUBLE_PRECISION: the define must match the libraries or memory is silently corrupted. Shared by the
# build and the installed package (gaittuneConfig.cmake), so that a consumer of gaittune::sim links the same
# libraries the project was built with. Sets gaittune_BULLET_FOUND; never fails by itself.
if(TARGET gaittune::bullet_float64)
  set(gaittune_BULLET_FOUND TRUE)
  return()
endif()
find_path(GAITTUNE_BULLET_INCLUDE_DIR btBulletDynamicsCommon.h PATH_SUFFIXES bullet)
set(gaittune_BULLET_FOUND TRUE)
set(_gaittune_bullet_libs)
foreach(_lib BulletDynamics BulletCollision LinearMath)
  find_library(GAITTUNE_BULLET_${_lib}_LIBRARY NAMES ${_lib}-float64)
  if(NOT GAITTUNE_BULLET_${_lib}_LIBRARY)
    set(gaittune_BULLET_FOUND FALSE)
  endif()
  list(APPEND _gaittune_bullet_libs ${GAITTUNE_BULLET_${_lib}_LIBRARY})
endforeach()
if(NOT GAITTUNE_BULLET_INCLUDE_DIR)
  set(gaittune_BULLET_FOUND FALSE)
endif()
if(gaittune_BULLET_FOUND)
  add_library(gaittune::bullet_float64 INTERFACE IMPORTED)
  set_target_properties(gaittune::bullet_float64 PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${GAITTUNE_BULLET_INCLUDE_DIR}"
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${GAITTUNE_BULLET_INCLUDE_DIR}"
    INTERFACE_COMPILE_DEFINITIONS BT_USE_DOUBLE_PRECISION
    INTERFACE_LINK_LIBRARIES "${_gaittune_bullet_libs}")
endif()
unset(_gaittune_bullet_libs)

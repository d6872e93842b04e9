# package:// path leaving its package directory (../secret.stl next to mypkg)
urdf: mesh_escape.urdf
package_paths: [pkgroot]
motors:
  - {joint: hinge, max_torque: 1.0}

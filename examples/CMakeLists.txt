# lego_add_example(NAME): examples/NAME.cpp → <build>/examples/NAME.
function(lego_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE lego::lego lego_instances)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_compile_definitions(${name} PRIVATE LEGO_SHARED_DATA_DIR="${LEGO_SHARED_DATA_DIR}"
    LEGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LEGO_VERSION="${PROJECT_VERSION}")
endfunction()

lego_add_example(humanoid_ik)
lego_add_example(inspect_model)
lego_add_example(inspect_motion)
lego_add_example(curate_robot)
lego_add_example(curate_dataset)
# nn/: trains the (isometric) autoencoder on a feature CSV (data/robots_screw.csv, data/robots_dh.csv).
lego_add_example(train_latent)
# retarget a BVH motion onto a robot / dataset design / the test humanoid; writes CSVs and viewer.html.
lego_add_example(retarget_motion)
# the PA-MPJPE table of docs/retargeting.md over every curated robot.
lego_add_example(retarget_table)
# the main job: trains the latent models, runs the paper's experiments, writes results/ (docs/reproduction.md).
lego_add_example(reproduce_paper)
# the latent-space report of docs/latent.md: reconstruction and decoder distortion per model, iso-weight sweep.
lego_add_example(latent_report)
find_package(Threads REQUIRED)
target_link_libraries(reproduce_paper PRIVATE Threads::Threads)
target_link_libraries(latent_report PRIVATE Threads::Threads)
# a user's motions in, the best robot out (MJCF, URDF, viewer, report); over MPI ranks when MPI is found.
lego_add_example(design_robot)
if(TARGET MPI::MPI_CXX)
  target_link_libraries(design_robot PRIVATE MPI::MPI_CXX)
  target_compile_definitions(design_robot PRIVATE LEGO_HAVE_MPI=1)
endif()

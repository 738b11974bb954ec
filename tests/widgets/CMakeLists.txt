# QtTest programs: the widgets (tests/widgets/) and adit-studio end to end (tests/studio/).
# Widgets without OpenGL run on Qt's offscreen platform; the 3D view and the e2e tests need
# the X server that the test command provides (xvfb-run, README).
include(AditGui)

set(ADIT_GUI_TEST_XDG ${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime)
file(MAKE_DIRECTORY ${ADIT_GUI_TEST_XDG})
file(CHMOD ${ADIT_GUI_TEST_XDG} DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

adit_library(adit_gui_test_support SOURCES gui_test_support.cpp DEPS Qt5::Gui VTK::ImagingCore VTK::IOImage)
target_compile_definitions(adit_gui_test_support PRIVATE ADIT_TEST_DATA_DIR="${ADIT_TEST_DATA_DIR}"
                                                         ADIT_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")

# adit_qtest(NAME SOURCES ... DEPS ... [GL] [FUNCTIONS f ...]): one ctest test per listed
# test function (named Program.function), or one for the whole program.
function(adit_qtest name)
  cmake_parse_arguments(ARG "GL" "" "SOURCES;DEPS;FUNCTIONS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} adit_gui_test_support adit_test_support Qt5::Test)
  target_compile_definitions(${name} PRIVATE ADIT_TEST_DATA_DIR="${ADIT_TEST_DATA_DIR}"
                                             ADIT_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  adit_warnings(${name})
  vtk_module_autoinit(TARGETS ${name} MODULES ${ADIT_VTK_AUTOINIT_MODULES})
  set(env "XDG_RUNTIME_DIR=${ADIT_GUI_TEST_XDG}")
  if(NOT ARG_GL)
    list(APPEND env "QT_QPA_PLATFORM=offscreen")
  endif()
  set(label $<IF:$<BOOL:${ARG_GL}>,gui-gl,gui>)
  if(ARG_FUNCTIONS)
    foreach(f ${ARG_FUNCTIONS})
      add_test(NAME ${name}.${f} COMMAND ${name} ${f})
      set_tests_properties(${name}.${f} PROPERTIES ENVIRONMENT "${env}" LABELS "${label}")
    endforeach()
  else()
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${env}" LABELS "${label}")
  endif()
endfunction()

adit_qtest(ParameterPanel SOURCES parameter_panel_test.cpp DEPS adit_widgets adit_project
  FUNCTIONS buildsOneEditorPerFieldWithUnitRangeAndHelp editsWriteIntoTheStructWithBeforeAndAfter
            valuesOutsideTheRangeOrNotNumbersAreNotWritten setValueChangesStructAndEditorWithoutAnEditSignal
            refreshShowsChangesMadeOutsideThePanel groupsCollapseAndTheFilterShowsMatchingFieldsOnly
            everyRegisteredStepGetsAPanel)
adit_qtest(JobPanel SOURCES job_panel_test.cpp DEPS adit_widgets
  FUNCTIONS theRowFollowsTheJobsProgress theCancelButtonStopsTheWorkAtItsNextCheck aFailedJobShowsTheEnginesMessage
            anUnexpectedExceptionIsAnInternalErrorNotACrash etaComesFromTheStageRate clearFinishedRemovesOnlyFinishedJobs
            destroyingARunningJobCancelsAndWaitsForIt durationsPrintAsMinutesAndSeconds)
adit_qtest(ProjectTree SOURCES ${PROJECT_SOURCE_DIR}/tests/studio/project_tree_test.cpp
                                ${PROJECT_SOURCE_DIR}/tests/engine/pipeline/room_recipe.cpp
  DEPS adit_studio adit_pipeline adit_io_files
  FUNCTIONS showsTheLogsRunsAndMapsOfAProjectFolder aMissingLogIsMarked activatingAnItemAsksToOpenItsFile
            aPipelineReportIsListedAndOpensAsAReport aMapVersionSaysWhereItsReviewStandsAndWhetherItWasExported
            refreshingAfterAChangeShowsIt)
adit_qtest(RunPlots SOURCES ${PROJECT_SOURCE_DIR}/tests/studio/run_plots_test.cpp
                            ${PROJECT_SOURCE_DIR}/tests/studio/project_runs.cpp
  DEPS adit_studio adit_test_sample_logs
  FUNCTIONS aLocalizationsPlotsMarkItsEventsWhereTheyHappenedAndExport
            trajectoryErrorIsPlottedOverTimeAndDistanceWhenEvalKeptThePerPoseErrors)
adit_qtest(ResultsPage SOURCES ${PROJECT_SOURCE_DIR}/tests/studio/results_page_test.cpp
                               ${PROJECT_SOURCE_DIR}/tests/studio/project_runs.cpp
                               ${PROJECT_SOURCE_DIR}/tests/engine/pipeline/room_recipe.cpp
  DEPS adit_studio adit_test_sample_logs adit_io_files
  FUNCTIONS aMapcheckRunShowsTheNumbersOfItsOwnFile aKidnappedLocalizationSaysItsDelocalizationFirstAndShowsItsFigures
            aStepWithoutResultsSaysSo theUserGuideRendersWithItsPictures aMarkdownReportRendersWithItsTable)
adit_qtest(ReplayPage GL SOURCES ${PROJECT_SOURCE_DIR}/tests/studio/replay_page_test.cpp
                                  ${PROJECT_SOURCE_DIR}/tests/studio/project_runs.cpp
  DEPS adit_studio adit_test_sample_logs
  FUNCTIONS scrubbingShowsTheStateRecordedAtThatTime playingAdvancesTheTimeAtTheChosenSpeed
            theEventsAreMarkedOnTheTimelineAtTheirTimes aRunOfAnotherStepSaysItHasNoReplay
            thePoseToolOnTheReplayMapFillsANewLocalizeFormOnTheSameMap)
adit_qtest(ReviewPage GL SOURCES ${PROJECT_SOURCE_DIR}/tests/studio/review_page_test.cpp
                                  ${PROJECT_SOURCE_DIR}/tests/studio/workflow_project.cpp
  DEPS adit_studio adit_io_files
  FUNCTIONS aReviewIsFoundFixedByEditsIntoANewVersionSignedAndKeptInTheProject aFindingChosenIsZoomedToWithItsEvidence
            eachWorkflowTabOpensOnTheMapVersionTheTreeOffers aTabInTheBackgroundLoadsItsMapOnlyWhenShown
            theThreeDWallBandIsShownBesideTheGridOfAMapMadeFromASlamRun)
target_compile_definitions(ReviewPage PRIVATE ADIT_MAIN_JOB_PROJECT="${PROJECT_BINARY_DIR}/tests/e2e/main-job/demo.adit")
set_tests_properties(ReviewPage.theThreeDWallBandIsShownBesideTheGridOfAMapMadeFromASlamRun
                     PROPERTIES FIXTURES_REQUIRED main_job_project)
adit_qtest(ZonesPage GL SOURCES ${PROJECT_SOURCE_DIR}/tests/studio/zones_page_test.cpp
                                 ${PROJECT_SOURCE_DIR}/tests/studio/workflow_project.cpp
  DEPS adit_studio adit_io_files
  FUNCTIONS zonesAndTargetsDrawnOnTheMapAreSavedAsTheMapsZoneSet mixingPercentAndAbsoluteSpeedZonesIsRefusedWhenSaved)
adit_qtest(BundlePage GL SOURCES ${PROJECT_SOURCE_DIR}/tests/studio/bundle_page_test.cpp
                                  ${PROJECT_SOURCE_DIR}/tests/studio/workflow_project.cpp
  DEPS adit_studio adit_io_files
  FUNCTIONS aKeepoutDrawnInTheStudioIsInTheExportedBundleThatAditVerifies
            anUnsignedVersionIsRefusedUnlessForcedWithAReasonThatIsRecorded
            aDamagedBundleFailsItsCheckAndTheRestIsNotChecked aDriveIsReplayedAgainstAVerifiedBundle)
target_compile_definitions(BundlePage PRIVATE ADIT_CLI="$<TARGET_FILE:adit>"
                                              ADIT_MAIN_JOB_PROJECT="${PROJECT_BINARY_DIR}/tests/e2e/main-job/demo.adit")
set_tests_properties(BundlePage.aDriveIsReplayedAgainstAVerifiedBundle PROPERTIES FIXTURES_REQUIRED main_job_project)
add_dependencies(BundlePage adit)
adit_qtest(MergePage GL SOURCES ${PROJECT_SOURCE_DIR}/tests/studio/merge_page_test.cpp
                                 ${PROJECT_SOURCE_DIR}/tests/studio/workflow_project.cpp
  DEPS adit_studio adit_io_files
  FUNCTIONS aDraggedGuessMakesTheRefusedMergeRightAndAcceptKeepsC rejectRestoresAAsANewVersionAndTheHistoryRestoresAny)
adit_qtest(ViewFrames GL SOURCES ${PROJECT_SOURCE_DIR}/tests/studio/view_frames_test.cpp DEPS adit_studio adit_io_files adit_io_pcl
  FUNCTIONS aTrajectoryInALinkedFrameIsDrawnAligned withoutALinkALayerIsDrawnApartWithAWarning
            aMapFromElsewhereSeparatesTheProjectsTrajectoriesAndCloseLeavesNothing)
adit_qtest(GridMapView SOURCES grid_map_view_test.cpp DEPS adit_widgets
  FUNCTIONS showsAKnownMapCellByCellAtItsWorldPosition oneCellWallsStayVisibleWhenTheMapIsSmallerThanThePixels
            thePoseToolGivesThePositionPressedAndTheHeadingDragged
            oneToOneShowsOneCellPerScreenPixel
            theCursorReportsWorldCoordinatesCellAndValue theMeasureToolGivesTheDistanceOfADrag layersCanBeHiddenAndFaded
            anotherVersionShowsItsOccupiedCellsOverTheMap zoneAndTrajectoryLayersAppearOnlyWhenPresent)
adit_qtest(LayerList SOURCES layer_list_test.cpp DEPS adit_widgets
  FUNCTIONS layersOfTheSameNameAreToldApartByTheirFolder aSwatchIsTheLayersLegend removalIsAskedOnlyForRemovableLayers
            aLayerDrawnApartIsListedUnderOtherFramesWithItsWarning)
adit_qtest(CloudLod SOURCES cloud_lod_test.cpp DEPS adit_widgets
  FUNCTIONS decimationKeepsTheFirstPointOfEachVoxel theOverviewMeetsItsTargetOnASurfaceCloud smallCloudsKeepEveryPoint
            cloudDataHasAnOverviewOnlyAboveTheThreshold aLargeCloudIsSplitIntoEvenSubsamplesHoldingEveryPointOnce)
adit_qtest(CloudView GL SOURCES cloud_view_test.cpp DEPS adit_widgets
  FUNCTIONS aKnownCloudRendersLikeTheBaseline theTopPresetLooksStraightDownOrthographically
            theOverviewIsDrawnWhileTheCameraMovesAndTheFullCloudPartByPartWhenStill
            aClickInThePickToolReportsTheCloudPointUnderTheCursor aPickOnAMovedLayerReportsThePointWhereItIsDrawn
            aMouseClickWithThePickAndMeasureToolsMarksAndReportsThePoints
            measuringTwoPointsGivesTheirDistance
            layersCanBeHiddenAndTheColourModeChanged)
# End to end: one program (its last test uses the first test's run); it simulates, so it
# gets the serial slot of the simulator tests' size.
adit_qtest(StudioE2e GL SOURCES ${PROJECT_SOURCE_DIR}/tests/studio/studio_e2e_test.cpp DEPS adit_studio)
target_compile_definitions(StudioE2e PRIVATE ADIT_STUDIO="$<TARGET_FILE:adit-studio>")
add_dependencies(StudioE2e adit-studio)
set_tests_properties(StudioE2e PROPERTIES TIMEOUT 900)

# Each page of a run through --screenshot, compared with its baseline (tests/data/screenshots).
adit_qtest(PageScreenshots GL SOURCES ${PROJECT_SOURCE_DIR}/tests/studio/page_screenshots_test.cpp
                                      ${PROJECT_SOURCE_DIR}/tests/studio/project_runs.cpp
                                      ${PROJECT_SOURCE_DIR}/tests/studio/workflow_project.cpp
  DEPS adit_studio adit_test_sample_logs adit_io_files
  FUNCTIONS theResultsPageLooksLikeItsBaseline thePlotsPageLooksLikeItsBaseline theReplayPageLooksLikeItsBaseline
            theReviewPageLooksLikeItsBaseline theZonesPageLooksLikeItsBaseline theMergePageLooksLikeItsBaseline
            theBundlePageLooksLikeItsBaseline)
target_compile_definitions(PageScreenshots PRIVATE ADIT_STUDIO="$<TARGET_FILE:adit-studio>")
add_dependencies(PageScreenshots adit-studio)

# The studio runs every registered step as the CLI does (same outputs); on the sample logs.
adit_qtest(StudioSteps GL SOURCES ${PROJECT_SOURCE_DIR}/tests/studio/studio_steps_test.cpp
           DEPS adit_studio adit_test_sample_logs)
target_compile_definitions(StudioSteps PRIVATE ADIT_CLI="$<TARGET_FILE:adit>" ADIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(StudioSteps adit)
set_tests_properties(StudioSteps PROPERTIES TIMEOUT 1200)

# The Debian package (cpack) installs and starts. Slow (it strips and packs both programs).
add_test(NAME Packaging.DebInstallsAndStarts
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/studio/deb_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/deb)
set_tests_properties(Packaging.DebInstallsAndStarts PROPERTIES LABELS packaging TIMEOUT 900 RUN_SERIAL TRUE
                     ENVIRONMENT "XDG_RUNTIME_DIR=${ADIT_GUI_TEST_XDG}")

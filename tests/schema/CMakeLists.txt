# docs/scene.schema.json against the shipped scenes, the files in good/ and bad/, and the loader
# (the built tool must reject every bad file). Debian's interpreter: python3-jsonschema.
if(TARGET lanecast)
  add_test(NAME scene_schema
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_scene_schema.py ${PROJECT_SOURCE_DIR}
            --tool $<TARGET_FILE:lanecast>)
endif()

// The exported glTF opened by Assimp (Debian's libassimp, the importer behind flypath's mesh
// loading): a real reader besides Blender, and one that runs wherever the project builds (CI
// too). Assimp's glTF 2.0 importer checks the file's structure as it reads it (the embedded
// buffer, buffer views, accessors, the camera, the animation's samplers and targets); its
// camera node's translation and rotation keys must be the cameras the file was written from,
// at the times frame / fps, in glTF's y-up world: (x, y, z) -> (x, z, -y) for a z-up path.

#include <string>
#include <vector>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "export/format_writers.h"
#include "export/test_cameras.h"

namespace {

using namespace flypath;

// Frames 3, 4, ... 32 of random cameras (fixed seed), the first along +x; `animated`: the fov
// and the lens keyed (the lens in the node's extras, which Assimp keeps as metadata).
exporting::CameraExport randomCameras(bool animated) {
  return flypath::testing::randomCameras(
      {.fixed = {flypath::testing::cameraLookingAlong(3, {1, 2, 3}, {1, 0, 0}, {0, 0, 1}, 50)},
       .endFrame = 33,
       .seed = 7,
       .extent = 50.0,
       .animated = animated});
}

// glTF's y-up world from flypath's z-up one, as the writer promises: (x, y, z) -> (x, z, -y).
glm::dvec3 gltfFromFlypath(glm::dvec3 v) {
  return {v.x, v.z, -v.y};
}

// The numbers of the array `key` of a node's metadata (glTF extras), or none.
std::vector<double> metadataArray(const aiNode& node, const char* key) {
  std::vector<double> values;
  if (!node.mMetaData) return values;
  for (unsigned k = 0; k < node.mMetaData->mNumProperties; ++k) {
    if (std::string(node.mMetaData->mKeys[k].C_Str()) != key) continue;
    EXPECT_EQ(node.mMetaData->mValues[k].mType, AI_AIMETADATA) << key;
    const auto* array = static_cast<const aiMetadata*>(node.mMetaData->mValues[k].mData);
    for (unsigned i = 0; i < array->mNumProperties; ++i) {
      EXPECT_EQ(array->mValues[i].mType, AI_DOUBLE) << key << " " << i;
      values.push_back(*static_cast<const double*>(array->mValues[i].mData));
    }
  }
  return values;
}

class GltfInAssimp : public ::testing::TestWithParam<bool> {};

TEST_P(GltfInAssimp, ReadsTheCameraAndItsKeysAsWritten) {
  const exporting::CameraExport cameras = randomCameras(GetParam());
  const exporting::ExportedFiles files = exporting::writeGltf(cameras);
  ASSERT_EQ(files.size(), 1u);
  const std::string& text = files[0].text;

  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFileFromMemory(text.data(), text.size(), 0, "gltf");
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(scene->mNumCameras, 1u);
  const aiCamera& cam = *scene->mCameras[0];
  EXPECT_FLOAT_EQ(cam.mAspect, 640.0f / 360.0f);
  EXPECT_GT(cam.mClipPlaneNear, 0.0f);
  const aiNode* node = scene->mRootNode->FindNode(cam.mName);
  ASSERT_NE(node, nullptr) << cam.mName.C_Str();
  EXPECT_STREQ(node->mName.C_Str(), "flypath_camera");
  // The lens (keyed with the animated set) in the node's extras, which Assimp keeps as the
  // node's metadata: one double per frame, as written (to the last bits: Assimp's RapidJSON
  // does not parse with full precision).
  const std::vector<double> apertures = metadataArray(*node, "flypath_aperture");
  const std::vector<double> focus = metadataArray(*node, "flypath_focus");
  ASSERT_EQ(apertures.size(), GetParam() ? cameras.frames.size() : 0u);
  ASSERT_EQ(focus.size(), apertures.size());
  for (size_t i = 0; i < apertures.size(); ++i) {
    EXPECT_DOUBLE_EQ(apertures[i], cameras.frames[i].apertureRadius) << "frame " << i;
    EXPECT_DOUBLE_EQ(focus[i], cameras.frames[i].focusDistance) << "frame " << i;
  }

  // An animated fov is a second animation (KHR_animation_pointer), which Assimp 5.2 misreads
  // as a translation; the camera's own animation comes first and is read right.
  ASSERT_EQ(scene->mNumAnimations, GetParam() ? 2u : 1u);
  const aiAnimation& animation = *scene->mAnimations[0];
  EXPECT_STREQ(animation.mName.C_Str(), "flypath_camera");
  const aiNodeAnim* channel = nullptr;
  for (unsigned i = 0; i < animation.mNumChannels; ++i)
    if (animation.mChannels[i]->mNodeName == node->mName) channel = animation.mChannels[i];
  ASSERT_NE(channel, nullptr);
  const size_t n = cameras.frames.size();
  ASSERT_EQ(channel->mNumPositionKeys, n);
  ASSERT_EQ(channel->mNumRotationKeys, n);
  const double ticksPerSecond = animation.mTicksPerSecond > 0 ? animation.mTicksPerSecond : 1.0;
  for (size_t i = 0; i < n; ++i) {
    const path::CameraFrame& c = cameras.frames[i];
    SCOPED_TRACE("frame " + std::to_string(c.frame));
    const aiVectorKey& position = channel->mPositionKeys[i];
    const aiQuatKey& rotation = channel->mRotationKeys[i];
    // Times: frame / fps (float32 in the file).
    EXPECT_NEAR(position.mTime / ticksPerSecond, c.frame / cameras.fps, 1e-5);
    EXPECT_NEAR(rotation.mTime / ticksPerSecond, c.frame / cameras.fps, 1e-5);
    const glm::dvec3 p = gltfFromFlypath(c.position);
    EXPECT_NEAR(position.mValue.x, p.x, 1e-5 * std::max(1.0, std::abs(p.x)));
    EXPECT_NEAR(position.mValue.y, p.y, 1e-5 * std::max(1.0, std::abs(p.y)));
    EXPECT_NEAR(position.mValue.z, p.z, 1e-5 * std::max(1.0, std::abs(p.z)));
    // The rotation takes glTF's camera axes (x right, y up, looking down -z) to the camera's.
    const aiQuaternion& q = rotation.mValue;
    const glm::dquat r(q.w, q.x, q.y, q.z);
    EXPECT_NEAR(glm::length(r), 1.0, 1e-6);
    const glm::dvec3 right = r * glm::dvec3(1, 0, 0), up = r * glm::dvec3(0, 1, 0),
                     forward = r * glm::dvec3(0, 0, -1);
    const glm::dvec3 wantRight = gltfFromFlypath(c.right), wantUp = gltfFromFlypath(c.up),
                     wantForward = gltfFromFlypath(c.gaze);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(right[k], wantRight[k], 2e-6) << "right " << k;
      EXPECT_NEAR(up[k], wantUp[k], 2e-6) << "up " << k;
      EXPECT_NEAR(forward[k], wantForward[k], 2e-6) << "gaze " << k;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ConstantAndAnimatedFovAndLens, GltfInAssimp, ::testing::Bool());

}  // namespace

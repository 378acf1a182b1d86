// The worker process that Assimp imports run in: a crash, a throw or a hang
// there is an error here, and this test process lives on; from many
// threads at once too (the Concurrency suite runs under `make test-tsan`).
#include <gtest/gtest.h>

#include <csignal>
#include <thread>
#include <unistd.h>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "tes3/assimp_worker.h"
#include "tes3/models_assimp.h"
#include "vfs/vfs.h"

namespace lx::tes3 {
namespace {

TEST(AssimpWorker, BringsBackWhatTheWorkReturned) {
  std::string big(3 << 20, 'x');  // more than a pipe holds: read while the child writes
  big[12345] = 'y';
  WorkerResult r = run_in_worker([&] { return big; });
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.data, big);
  WorkerResult empty = run_in_worker([] { return std::string(); });
  ASSERT_TRUE(empty.ok) << empty.error;
  EXPECT_EQ(empty.data, "");
}

TEST(AssimpWorker, ACrashIsAnErrorNotTheEndOfThisProcess) {
  WorkerResult segv = run_in_worker([]() -> std::string {
    std::raise(SIGSEGV);
    return "unreachable";
  });
  EXPECT_FALSE(segv.ok);
  EXPECT_EQ(segv.error, "the worker process crashed with signal 11 (SIGSEGV)");
  WorkerResult abrt = run_in_worker([]() -> std::string { std::abort(); });
  EXPECT_FALSE(abrt.ok);
  EXPECT_EQ(abrt.error, "the worker process crashed with signal 6 (SIGABRT)");
  WorkerResult exited = run_in_worker([]() -> std::string { ::_exit(7); });
  EXPECT_EQ(exited.error, "the worker process exited with status 7");
}

TEST(AssimpWorker, AThrowComesBackAsItsMessage) {
  WorkerResult r = run_in_worker([]() -> std::string { throw std::runtime_error("no such mesh"); });
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "no such mesh");
}

TEST(AssimpWorker, AHangIsStoppedAtTheTimeout) {
  auto start = std::chrono::steady_clock::now();
  WorkerResult r = run_in_worker(
      []() -> std::string {
        ::sleep(60);
        return "late";
      },
      {.timeout = std::chrono::milliseconds(300)});
  auto took = std::chrono::steady_clock::now() - start;
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "the worker process took longer than 300 ms and was stopped");
  EXPECT_LT(took, std::chrono::seconds(10));
}

TEST(AssimpWorker, TooMuchOutputIsStopped) {
  WorkerResult r = run_in_worker([] { return std::string(1 << 20, 'z'); }, {.max_output = 1000});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "the worker process sent more than 1000 bytes and was stopped");
}

// A skinned triangle whose <v> names joint 1000 of a one-joint skin, with
// an inverse-bind-matrix accessor of 1000 matrices over a 16-float array.
// Debian's Assimp 5.2.5 fails an ai_assert on it (ColladaLoader.cpp,
// "pos < pData.mValues.size()") and aborts the process it runs in: here it
// must be an error naming the file, and this process goes on.
std::string bad_skin() {
  return R"(<?xml version="1.0"?><COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><up_axis>Z_UP</up_axis></asset>
<library_geometries><geometry id="g"><mesh>
 <source id="p"><float_array id="pa" count="9">0 0 0 1 0 0 0 1 0</float_array><technique_common>
  <accessor source="#pa" count="3" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
 <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
 <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles></mesh></geometry></library_geometries>
<library_controllers><controller id="c"><skin source="#g">
 <source id="j"><Name_array id="ja" count="1">bone</Name_array><technique_common><accessor source="#ja" count="1" stride="1"><param name="JOINT" type="name"/></accessor></technique_common></source>
 <source id="m"><float_array id="ma" count="16">1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1</float_array><technique_common><accessor source="#ma" count="1000" stride="16"><param name="TRANSFORM" type="float4x4"/></accessor></technique_common></source>
 <source id="w"><float_array id="wa" count="1">1</float_array><technique_common><accessor source="#wa" count="1" stride="1"><param name="WEIGHT" type="float"/></accessor></technique_common></source>
 <joints><input semantic="JOINT" source="#j"/><input semantic="INV_BIND_MATRIX" source="#m"/></joints>
 <vertex_weights count="3"><input semantic="JOINT" source="#j" offset="0"/><input semantic="WEIGHT" source="#w" offset="1"/>
  <vcount>1 1 1</vcount><v>1000 0 1000 5000 1000 0</v></vertex_weights></skin></controller></library_controllers>
<library_visual_scenes><visual_scene id="s"><node id="bone" name="bone" type="JOINT"/>
 <node id="n"><instance_controller url="#c"><skeleton>#bone</skeleton></instance_controller></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene></COLLADA>)";
}

TEST(AssimpWorker, ASkinThatAbortsAssimpIsAnError) {
  std::string dae = bad_skin();
  ParsedModel m = parse_with_assimp({reinterpret_cast<const uint8_t*>(dae.data()), dae.size()}, "meshes\\bad_skin.dae");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error.rfind("meshes\\bad_skin.dae: parse error: ", 0), 0u) << m.error;
  EXPECT_NE(m.error.find("Collada document"), std::string::npos) << m.error;
}

// Through the model cache, as a cell build asks: the bad model is an error
// (the cell builder then draws its placeholder), the good one beside it loads.
TEST(AssimpWorker, ABadModelInTheDataIsAnErrorAndTheRestLoads) {
  test::TempDir dir;
  std::filesystem::create_directories(dir / "meshes");
  std::string bad = bad_skin(), good = "v 0 0 0\nv 4 0 0\nv 4 4 0\nf 1 2 3\n";
  write_file(dir / "meshes/bad_skin.dae", {reinterpret_cast<const uint8_t*>(bad.data()), bad.size()});
  write_file(dir / "meshes/tri.obj", {reinterpret_cast<const uint8_t*>(good.data()), good.size()});
  vfs::Config cfg;
  cfg.data_dirs = {dir.path()};
  vfs::Vfs v(cfg);
  ModelLibrary lib(v);
  scene::Scene sc;
  SceneModels models(sc, lib, v);
  const PlacedModel& broken = models.place("meshes\\bad_skin.dae");
  ASSERT_NE(broken.model, nullptr);
  EXPECT_FALSE(broken.model->ok());
  EXPECT_NE(broken.model->error.find("meshes\\bad_skin.dae: parse error"), std::string::npos) << broken.model->error;
  EXPECT_TRUE(broken.parts.empty());
  const PlacedModel& fine = models.place("meshes\\tri.obj");
  ASSERT_TRUE(fine.model && fine.model->ok()) << fine.model->error;
  EXPECT_EQ(fine.parts.size(), 1u);
}

TEST(AssimpWorkerConcurrency, ManyThreadsImportAndCrashAtOnce) {
  const std::string obj = "v 0 0 0\nv 4 0 0\nv 4 4 0\nv 0 4 0\nf 1 2 3 4\n";
  constexpr int kThreads = 8, kRounds = 6;
  std::vector<int> good(kThreads), crashed(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int k = 0; k < kRounds; ++k) {
        if ((k + t) % 3 == 0) {
          WorkerResult r = run_in_worker([]() -> std::string {
            std::raise(SIGSEGV);
            return {};
          });
          if (!r.ok && r.error.find("SIGSEGV") != std::string::npos) ++crashed[t];
        } else {
          ParsedModel m = parse_with_assimp({reinterpret_cast<const uint8_t*>(obj.data()), obj.size()}, "quad.obj");
          if (m.ok() && m.shapes.size() == 1 && m.shapes[0].mesh.triangle_count() == 2) ++good[t];
        }
      }
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) {
    int crashes = 0;
    for (int k = 0; k < kRounds; ++k) crashes += (k + t) % 3 == 0;
    EXPECT_EQ(crashed[t], crashes) << "thread " << t;
    EXPECT_EQ(good[t], kRounds - crashes) << "thread " << t;
  }
}

}  // namespace
}  // namespace lx::tes3

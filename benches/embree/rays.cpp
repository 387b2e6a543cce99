// Embree 3's ray rate on a mesh, for benches/compare-embree.sh: reads an OBJ (v and f lines,
// polygons as fans), builds Embree's default scene (its SAH BVH), and casts the same rays as
// grafika's ray tracer on the scene format's camera: one primary ray through each pixel centre
// and, where it hits a face turned towards the light, one shadow ray to the light
// (rtcOccluded1, the any-hit query). Prints build and ray-casting times and Mrays/s.
//
//   rays MESH.obj THREADS WIDTH HEIGHT ex ey ez lx ly lz ux uy uz VFOV px py pz
//
// Rows are split among THREADS std::threads; Embree's own build threads are set to match.
#include <embree3/rtcore.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

struct V { double x, y, z; };
static V sub(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
static V add(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
static V mul(V a, double s) { return {a.x * s, a.y * s, a.z * s}; }
static double dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static V cross(V a, V b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
static V unit(V a) { return mul(a, 1.0 / std::sqrt(dot(a, a))); }

int main(int argc, char** argv) {
    if (argc != 19) {
        std::fprintf(stderr, "usage: rays MESH.obj THREADS W H eye(3) look_at(3) up(3) vfov light(3)\n");
        return 2;
    }
    int threads = std::atoi(argv[2]), w = std::atoi(argv[3]), h = std::atoi(argv[4]);
    auto arg = [&](int i) { return std::atof(argv[i]); };
    V eye{arg(5), arg(6), arg(7)}, at{arg(8), arg(9), arg(10)}, up{arg(11), arg(12), arg(13)};
    double vfov = arg(14);
    V light{arg(15), arg(16), arg(17)};
    (void)arg(18);

    std::vector<float> pos;
    std::vector<unsigned> idx;
    {
        std::ifstream in(argv[1]);
        std::string line;
        while (std::getline(in, line)) {
            if (line.size() < 2) continue;
            std::istringstream s(line);
            std::string tag;
            s >> tag;
            if (tag == "v") {
                double x, y, z;
                s >> x >> y >> z;
                pos.insert(pos.end(), {float(x), float(y), float(z)});
            } else if (tag == "f") {
                std::vector<unsigned> f;
                std::string word;
                while (s >> word) f.push_back(unsigned(std::atol(word.c_str()) - 1));
                for (size_t k = 1; k + 1 < f.size(); k++) idx.insert(idx.end(), {f[0], f[k], f[k + 1]});
            }
        }
    }
    size_t nv = pos.size() / 3, nt = idx.size() / 3;

    std::string config = "threads=" + std::to_string(threads);
    RTCDevice device = rtcNewDevice(config.c_str());
    auto t0 = std::chrono::steady_clock::now();
    RTCScene scene = rtcNewScene(device);
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    float* vb = (float*)rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), nv);
    unsigned* ib = (unsigned*)rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), nt);
    std::copy(pos.begin(), pos.end(), vb);
    std::copy(idx.begin(), idx.end(), ib);
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene, geom);
    rtcReleaseGeometry(geom);
    rtcCommitScene(scene);
    auto t1 = std::chrono::steady_clock::now();

    V f = unit(sub(at, eye)), r = unit(cross(f, up)), u = cross(r, f);
    double sy = std::tan(vfov * M_PI / 360.0), sx = sy * w / h;
    std::atomic<long> primary{0}, shadow{0}, hits{0}, lit{0};
    auto work = [&](int part) {
        long np = 0, ns = 0, nh = 0, nl = 0;
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        for (int j = part; j < h; j += threads) {
            for (int i = 0; i < w; i++) {
                double x = (2.0 * (i + 0.5) / w - 1.0) * sx, y = (1.0 - 2.0 * (j + 0.5) / h) * sy;
                V d = unit(add(f, add(mul(r, x), mul(u, y))));
                RTCRayHit rh;
                rh.ray.org_x = eye.x; rh.ray.org_y = eye.y; rh.ray.org_z = eye.z;
                rh.ray.dir_x = d.x; rh.ray.dir_y = d.y; rh.ray.dir_z = d.z;
                rh.ray.tnear = 1e-4f; rh.ray.tfar = INFINITY; rh.ray.mask = ~0u; rh.ray.flags = 0; rh.ray.time = 0;
                rh.hit.geomID = RTC_INVALID_GEOMETRY_ID; rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                rtcIntersect1(scene, &ctx, &rh);
                np++;
                if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
                nh++;
                V p = add(eye, mul(d, rh.ray.tfar));
                V n = unit(V{rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z});
                if (dot(n, d) > 0) n = mul(n, -1);
                V tl = sub(light, p);
                double dist = std::sqrt(dot(tl, tl));
                V l = mul(tl, 1.0 / dist);
                if (dot(n, l) <= 1e-10) continue;
                RTCRay sr;
                sr.org_x = p.x; sr.org_y = p.y; sr.org_z = p.z;
                sr.dir_x = l.x; sr.dir_y = l.y; sr.dir_z = l.z;
                sr.tnear = 1e-3f; sr.tfar = float(dist - 1e-3); sr.mask = ~0u; sr.flags = 0; sr.time = 0;
                rtcOccluded1(scene, &ctx, &sr);
                ns++;
                if (sr.tfar >= 0) nl++;
            }
        }
        primary += np; shadow += ns; hits += nh; lit += nl;
    };
    std::vector<std::thread> pool;
    for (int k = 0; k < threads; k++) pool.emplace_back(work, k);
    for (auto& t : pool) t.join();
    auto t2 = std::chrono::steady_clock::now();
    double build = std::chrono::duration<double>(t1 - t0).count(), cast = std::chrono::duration<double>(t2 - t1).count();
    long total = primary + shadow;
    std::printf("embree: %zu triangles built in %.3f s; %ld rays (primary %ld, shadow %ld; %ld hits, %ld lit) in %.3f s, %.2f Mrays/s\n",
                nt, build, total, long(primary), long(shadow), long(hits), long(lit), cast, total / cast / 1e6);
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
    return 0;
}

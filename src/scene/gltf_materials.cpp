// glTF materials (see gltf_materials.hpp and docs/design-notes.md).
//
//   F0 = mix(0.04, base, metallic)   g = (1 − roughness)²   (base = baseColorFactor.rgb)
//   md factor = base × (1 − metallic) + F0 × (1 − g)      md map = baseColorTexture
//   ms        = min(F0 × g × (sh + 8) / 8, 1)
//   sh        = 2 / roughness⁴ − 2, clamped to [1, 1000]
//   ma        = 0.2 × md factor  (the chapter's 0.2, tinted like the surface)
// Why (docs/design-notes.md, "glTF materials in Phong terms"): the rough part of the specular
// lobe spreads its energy like diffuse light, so it is counted as diffuse, and the glossy
// part gets the normalized lobe's peak; glTF's default material is then a white diffuse
// surface, not a broad white highlight over everything.
//   me        = emissiveFactor × KHR_materials_emissive_strength   me map = emissiveTexture
//   opacity   = baseColorFactor.a
//   doubleSided: lit two-sided and never culled (Material::doubleSided)
// metallicRoughnessTexture, normalTexture and occlusionTexture have no term in the chapter's
// model and are ignored; so is alphaMode.

#include "scene/gltf_materials.hpp"

#include "image/png.hpp"
#include "scene/gltf_accessors.hpp"
#include "scene/load_warnings.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <unistd.h>

namespace phong::gltf {
namespace {

constexpr int kRepeat = 10497, kClampToEdge = 33071, kMirroredRepeat = 33648;

// libpng and libjpeg read from files; an embedded image goes through a private temporary
// file (O_EXCL, removed on every path) rather than a second set of in-memory readers.
class TemporaryFile {
  public:
    explicit TemporaryFile(const Bytes& bytes) {
        static std::atomic<unsigned> counter{0};
        path_ = (std::filesystem::temp_directory_path() /
                 ("phong-image-" + std::to_string(getpid()) + "-" + std::to_string(counter++)))
                    .string();
        int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
        bool ok = fd >= 0 && ::write(fd, bytes.data(), bytes.size()) == ssize_t(bytes.size());
        if (fd >= 0) ::close(fd);
        if (!ok) path_.clear();
    }
    ~TemporaryFile() {
        if (!path_.empty()) std::remove(path_.c_str());
    }
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    const std::string& path() const { return path_; }

  private:
    std::string path_;
};

Image decodeEmbedded(const Bytes& bytes, const json::Value& where) {
    TemporaryFile file(bytes);
    if (file.path().empty()) throw where.error("cannot write a temporary file to decode the embedded image");
    try {
        return readImage(file.path());
    } catch (const Error& e) {
        std::string what = e.what();
        std::string prefix = file.path() + ": ";
        if (what.rfind(prefix, 0) == 0)
            what = what.substr(prefix.size()); // the temporary's name means nothing to a user
        throw where.error(what);
    }
}

Wrap wrapOf(GltfDocument& doc, const json::Value& texture, LoadWarnings& warnings) {
    std::optional<json::Value> samplerRef = texture.find("sampler");
    if (!samplerRef) return Wrap::Repeat;
    json::Value sampler = doc.item("samplers", samplerRef->indexBelow(doc.count("samplers"), "samplers"));
    int wrap[2] = {kRepeat, kRepeat};
    const char* keys[2] = {"wrapS", "wrapT"};
    for (int i = 0; i < 2; ++i)
        if (std::optional<json::Value> w = sampler.find(keys[i])) {
            wrap[i] = int(w->index());
            if (wrap[i] != kRepeat && wrap[i] != kClampToEdge && wrap[i] != kMirroredRepeat)
                throw w->error("unknown wrap mode " + std::to_string(wrap[i]));
            if (wrap[i] == kMirroredRepeat)
                warnings.warn(doc.path(), 0, "MIRRORED_REPEAT", w->pointer() + ": MIRRORED_REPEAT is drawn as REPEAT");
        }
    // One wrap mode per texture in phong: clamped only when both directions are.
    return wrap[0] == kClampToEdge && wrap[1] == kClampToEdge ? Wrap::ClampToEdge : Wrap::Repeat;
}

} // namespace

PhongTerms phongFromMetallicRoughness(glm::vec3 base, float metallic, float roughness) {
    glm::vec3 f0 = specularFromMetallic(base, metallic);
    float glossy = (1.0f - roughness) * (1.0f - roughness);
    PhongTerms t;
    t.sh = shininessFromRoughness(roughness);
    t.md = base * (1.0f - metallic) + f0 * (1.0f - glossy);
    // (sh + 8) / 8: the peak of the energy-normalized Blinn-Phong lobe, with the chapter's
    // diffuse term's missing 1/π folded in (Akenine-Möller et al., Real-Time Rendering §9.8).
    t.ms = glm::min(f0 * glossy * ((t.sh + 8.0f) / 8.0f), glm::vec3(1.0f));
    return t;
}

float shininessFromRoughness(float roughness) {
    // Blinn-Phong's exponent for the same highlight width as GGX with α = roughness²:
    // sh = 2/α² − 2 (Walter et al. 2007; Karis, "Specular BRDF reference").
    float r4 = roughness * roughness * roughness * roughness;
    if (r4 <= 0.0f) return 1000.0f;
    return std::clamp(2.0f / r4 - 2.0f, 1.0f, 1000.0f);
}

glm::vec3 specularFromMetallic(glm::vec3 baseColour, float metallic) {
    // Dielectrics reflect about 4 % at normal incidence, in white; metals reflect their colour.
    return glm::mix(glm::vec3(0.04f), baseColour, metallic);
}

Image MaterialReader::image(std::size_t index) {
    json::Value image = doc_.item("images", index);
    std::optional<json::Value> uri = image.find("uri"), view = image.find("bufferView");
    if (uri && view) throw image.error("has both uri and bufferView");
    if (view) return decodeEmbedded(readBufferView(doc_, *view), image);
    if (!uri) throw image.error("has neither uri nor bufferView");
    if (uri->string().rfind("data:", 0) == 0)
        return decodeEmbedded(readAssetUri(doc_.folder(), uri->string(), doc_.path(), uri->pointer()), image);
    std::string path = resolveAssetPath(doc_.folder(), uri->string(), doc_.path(), uri->pointer());
    try {
        return readImage(path);
    } catch (const Error& e) {
        throw uri->error(e.what());
    }
}

std::shared_ptr<const Texture> MaterialReader::texture(const json::Value& textureInfo) {
    textureInfo.expectObject();
    if (std::optional<json::Value> set = textureInfo.find("texCoord"); set && set->index() != 0)
        throw set->error("only TEXCOORD_0 is supported");
    json::Value texture =
        doc_.item("textures", textureInfo.get("index").indexBelow(doc_.count("textures"), "textures"));
    std::optional<json::Value> source = texture.find("source");
    if (!source) throw texture.error("has no source image (image extensions are not supported)");
    std::size_t imageIndex = source->indexBelow(doc_.count("images"), "images");
    Wrap wrap = wrapOf(doc_, texture, warnings_);
    auto [it, added] = textures_.try_emplace({imageIndex, wrap});
    if (added) {
        try {
            Texture t = Texture::fromImage(image(imageIndex), doc_.path() + "#/images/" + std::to_string(imageIndex));
            t.wrap = wrap;
            it->second = std::make_shared<const Texture>(std::move(t));
        } catch (...) {
            textures_.erase(it);
            throw;
        }
    }
    return it->second;
}

Material MaterialReader::material(std::optional<std::size_t> index) {
    Material m;
    glm::vec4 base{1.0f};
    float metallic = 1.0f, roughness = 1.0f; // glTF's defaults, also for "no material"
    std::optional<json::Value> value;
    if (index) value = doc_.item("materials", *index);
    std::optional<json::Value> pbr = value ? value->find("pbrMetallicRoughness") : std::nullopt;
    if (pbr) {
        if (std::optional<json::Value> f = pbr->find("baseColorFactor")) {
            std::vector<float> v = f->numbers(4);
            base = {v[0], v[1], v[2], v[3]};
            if (*std::min_element(v.begin(), v.end()) < 0.0f || *std::max_element(v.begin(), v.end()) > 1.0f)
                throw f->error("expected 4 numbers in [0, 1]");
        }
        if (std::optional<json::Value> f = pbr->find("metallicFactor")) metallic = float(f->inRange(0.0, 1.0));
        if (std::optional<json::Value> f = pbr->find("roughnessFactor")) roughness = float(f->inRange(0.0, 1.0));
        if (std::optional<json::Value> t = pbr->find("baseColorTexture")) m.diffuseMap = texture(*t);
    }
    PhongTerms terms = phongFromMetallicRoughness(glm::vec3(base), metallic, roughness);
    m.diffuse = terms.md;
    m.opacity = base.a;
    m.specular = terms.ms;
    m.shininess = terms.sh;
    m.ambient = 0.2f * terms.md;
    if (!value) return m;
    if (std::optional<json::Value> d = value->find("doubleSided")) m.doubleSided = d->boolean();
    if (std::optional<json::Value> f = value->find("emissiveFactor")) m.emissive = f->colour();
    if (std::optional<json::Value> t = value->find("emissiveTexture")) m.emissiveMap = texture(*t);
    std::optional<json::Value> extensions = value->find("extensions");
    if (std::optional<json::Value> strength =
            extensions ? extensions->find("KHR_materials_emissive_strength") : std::nullopt)
        if (std::optional<json::Value> s = strength->find("emissiveStrength")) {
            double k = s->number();
            if (k < 0.0) throw s->error("expected a number ≥ 0");
            m.emissive *= float(k);
        }
    return m;
}

} // namespace phong::gltf

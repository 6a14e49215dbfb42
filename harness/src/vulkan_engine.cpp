// harness/src/vulkan_engine.cpp: the vulkan engine: Mesa's lavapipe through the Vulkan API.
//
// A headless instance (no surface, no window system), the lavapipe device, and per session one
// target (vk450) in one stage: the generator's vk450 kernels, flattened by the preprocessor and
// compiled by glslang for the Vulkan client (compile::spirv_for_vulkan), run
//   comp   storage buffers in, storage buffers out, local_size_x = 64, one invocation per sample
//   frag   the inputs in an RGBA32F sampled image, one triangle over the viewport, the results in
//          RGBA32F colour attachments copied to a host buffer
//   vert   one point per sample on its pixel, which fetches its inputs from the image; the
//          harness's fragment shader writes its varyings to the colour attachments
// exactly as the GL executor runs them (staging.hpp's layouts). Vulkan's framebuffer y points
// down where GL's points up, but gl_FragCoord, the points' pixels and the rows read back all
// count from the framebuffer's first row, so sample s is pixel s in both.
//
// libvulkan is opened at run time (like OSMesa), so the shadebook program does not load the
// Vulkan loader unless a vulkan configuration runs. Every VkResult is checked and named. With
// SHADEBOOK_VULKAN_VALIDATION=1, VK_LAYER_KHRONOS_validation is enabled and any message it sends
// fails the run that caused it (the tests run so). SHADEBOOK_VULKAN_TEST_MISUSE=1 is a test hook:
// every kernel run also makes one invalid call (a buffer with no usage), which the layer reports
// and lavapipe ignores, so a test can prove that what the layer says fails the run
// (tests/harness/engines_test.cpp, Vulkan.AMessageOfTheValidationLayerFailsTheRun).
#include <dlfcn.h>

#define VK_NO_PROTOTYPES
#include <vulkan/vulkan.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <memory>

#include "engines.hpp"
#include "shadebook/harness/flatten.hpp"
#include "shadebook/harness/gl.hpp"
#include "shadebook/harness/hlsl_kernel.hpp"
#include "shadebook/compile/compile.hpp"
#include "staging.hpp"

namespace shadebook::harness {
namespace {

using Clock = std::chrono::steady_clock;

const char* vk_result_name(VkResult r) {
  switch (r) {
#define SB_VK_CASE(x) \
  case x: return #x;
    SB_VK_CASE(VK_SUCCESS)
    SB_VK_CASE(VK_NOT_READY)
    SB_VK_CASE(VK_TIMEOUT)
    SB_VK_CASE(VK_EVENT_SET)
    SB_VK_CASE(VK_EVENT_RESET)
    SB_VK_CASE(VK_INCOMPLETE)
    SB_VK_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    SB_VK_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    SB_VK_CASE(VK_ERROR_INITIALIZATION_FAILED)
    SB_VK_CASE(VK_ERROR_DEVICE_LOST)
    SB_VK_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    SB_VK_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    SB_VK_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    SB_VK_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    SB_VK_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    SB_VK_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    SB_VK_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    SB_VK_CASE(VK_ERROR_FRAGMENTED_POOL)
    SB_VK_CASE(VK_ERROR_UNKNOWN)
    SB_VK_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    SB_VK_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    SB_VK_CASE(VK_ERROR_FRAGMENTATION)
    SB_VK_CASE(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
    SB_VK_CASE(VK_PIPELINE_COMPILE_REQUIRED)
    SB_VK_CASE(VK_ERROR_SURFACE_LOST_KHR)
    SB_VK_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    SB_VK_CASE(VK_SUBOPTIMAL_KHR)
    SB_VK_CASE(VK_ERROR_OUT_OF_DATE_KHR)
    SB_VK_CASE(VK_ERROR_INCOMPATIBLE_DISPLAY_KHR)
    SB_VK_CASE(VK_ERROR_VALIDATION_FAILED_EXT)
    SB_VK_CASE(VK_ERROR_INVALID_SHADER_NV)
#undef SB_VK_CASE
    default: return "an unknown VkResult";
  }
}

// Throws EngineError("<step>: VK_ERROR_...") unless r is VK_SUCCESS.
void check(VkResult r, const std::string& step) {
  if (r != VK_SUCCESS) throw EngineError("vulkan: " + step + ": " + vk_result_name(r) + " (" + std::to_string(r) + ")");
}

#define SB_VK_INSTANCE_FUNCTIONS(X)                                                                   \
  X(vkDestroyInstance) X(vkEnumeratePhysicalDevices) X(vkGetPhysicalDeviceProperties)                 \
  X(vkGetPhysicalDeviceProperties2) X(vkGetPhysicalDeviceQueueFamilyProperties)                       \
  X(vkGetPhysicalDeviceMemoryProperties) X(vkGetPhysicalDeviceFormatProperties) X(vkCreateDevice)     \
  X(vkGetDeviceProcAddr)

#define SB_VK_DEVICE_FUNCTIONS(X)                                                                     \
  X(vkDestroyDevice) X(vkGetDeviceQueue) X(vkCreateCommandPool) X(vkDestroyCommandPool)               \
  X(vkAllocateCommandBuffers) X(vkBeginCommandBuffer) X(vkEndCommandBuffer) X(vkResetCommandBuffer)   \
  X(vkQueueSubmit) X(vkDeviceWaitIdle) X(vkCreateFence) X(vkDestroyFence) X(vkWaitForFences)          \
  X(vkResetFences) X(vkCreateBuffer) X(vkDestroyBuffer) X(vkGetBufferMemoryRequirements)              \
  X(vkAllocateMemory) X(vkFreeMemory) X(vkBindBufferMemory) X(vkMapMemory) X(vkUnmapMemory)           \
  X(vkCreateImage) X(vkDestroyImage) X(vkGetImageMemoryRequirements) X(vkBindImageMemory)             \
  X(vkCreateImageView) X(vkDestroyImageView) X(vkCreateSampler) X(vkDestroySampler)                   \
  X(vkCreateShaderModule) X(vkDestroyShaderModule) X(vkCreateDescriptorSetLayout)                     \
  X(vkDestroyDescriptorSetLayout) X(vkCreatePipelineLayout) X(vkDestroyPipelineLayout)                \
  X(vkCreateComputePipelines) X(vkCreateGraphicsPipelines) X(vkDestroyPipeline)                       \
  X(vkCreateDescriptorPool) X(vkDestroyDescriptorPool) X(vkResetDescriptorPool)                       \
  X(vkAllocateDescriptorSets) X(vkUpdateDescriptorSets) X(vkCreateRenderPass) X(vkDestroyRenderPass)  \
  X(vkCreateFramebuffer) X(vkDestroyFramebuffer) X(vkCmdBindPipeline) X(vkCmdBindDescriptorSets)      \
  X(vkCmdDispatch) X(vkCmdPipelineBarrier) X(vkCmdCopyBufferToImage) X(vkCmdCopyImageToBuffer)        \
  X(vkCmdBeginRenderPass) X(vkCmdEndRenderPass) X(vkCmdBindVertexBuffers) X(vkCmdSetViewport)         \
  X(vkCmdSetScissor) X(vkCmdDraw)

struct Vk {
  PFN_vkGetInstanceProcAddr vkGetInstanceProcAddr = nullptr;
  PFN_vkCreateInstance vkCreateInstance = nullptr;
  PFN_vkEnumerateInstanceLayerProperties vkEnumerateInstanceLayerProperties = nullptr;
  PFN_vkCreateDebugUtilsMessengerEXT vkCreateDebugUtilsMessengerEXT = nullptr;
  PFN_vkDestroyDebugUtilsMessengerEXT vkDestroyDebugUtilsMessengerEXT = nullptr;
#define SB_VK_MEMBER(n) PFN_##n n = nullptr;
  SB_VK_INSTANCE_FUNCTIONS(SB_VK_MEMBER)
  SB_VK_DEVICE_FUNCTIONS(SB_VK_MEMBER)
#undef SB_VK_MEMBER
};

std::string version_text(std::uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
         std::to_string(VK_API_VERSION_PATCH(v));
}

VkShaderStageFlagBits vk_stage(Stage s) {
  return s == Stage::comp ? VK_SHADER_STAGE_COMPUTE_BIT : s == Stage::vert ? VK_SHADER_STAGE_VERTEX_BIT : VK_SHADER_STAGE_FRAGMENT_BIT;
}

compile::Stage validator_stage(VkShaderStageFlagBits s) {
  return s == VK_SHADER_STAGE_COMPUTE_BIT ? compile::Stage::comp
         : s == VK_SHADER_STAGE_VERTEX_BIT ? compile::Stage::vert
                                           : compile::Stage::frag;
}

// Destroys what a scope made, last first, however it ends (unless the device was abandoned).
class Cleanup {
 public:
  explicit Cleanup(const bool& lost) : lost_(lost) {}
  ~Cleanup() { run(); }
  Cleanup(const Cleanup&) = delete;
  Cleanup& operator=(const Cleanup&) = delete;
  void add(std::function<void()> f) { steps_.push_back(std::move(f)); }
  void run() {
    while (!steps_.empty()) {
      if (!lost_) steps_.back()();
      steps_.pop_back();
    }
  }

 private:
  const bool& lost_;
  std::vector<std::function<void()>> steps_;
};

constexpr VkFormat kFormat = VK_FORMAT_R32G32B32A32_SFLOAT;  // RGBA32F: the inputs and every result

class VulkanEngine;

// A host-visible, coherent buffer, mapped for its whole life.
struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
  VkDeviceSize size = 0;
  float* floats() const { return static_cast<float*>(mapped); }
};

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
};

class VulkanEngine : public Engine {
 public:
  VulkanEngine(const Config& c, const EngineOptions& o);
  ~VulkanEngine() override;
  std::unique_ptr<Session> open(pp::Target t, Stage s, std::string& why) override;
  // HLSL: glslang's HLSL front end writes Vulkan SPIR-V as it is, so the fragment and compute
  // kernels run here unchanged (no rewrite for GL_ARB_gl_spirv).
  using Engine::open;
  std::unique_ptr<Session> open(const std::string& language, Stage s, std::string& why) override {
    if (language != "hlsl") return Engine::open(language, s, why);
    why = hlsl_stage_unsupported(s);
    return why.empty() ? open(pp::Target::vk450, s, why) : nullptr;
  }

  Vk vk;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  std::uint32_t family = 0;
  VkPhysicalDeviceLimits limits{};
  EngineOptions options;
  SessionInfo info;
  bool lost = false;  // a submission never finished: nothing more is asked of the device
  std::vector<std::string> validation;  // what the validation layer said since the last check
  bool misuse = false;                  // SHADEBOOK_VULKAN_TEST_MISUSE: the test hook above

  // The test hook's invalid call: VUID-VkBufferCreateInfo-usage-requiredbitmask.
  void misuse_the_api();

  Buffer make_buffer(VkDeviceSize size, VkBufferUsageFlags usage, Cleanup& c);
  Image make_image(std::uint32_t w, std::uint32_t h, VkImageUsageFlags usage, Cleanup& c);
  // Throws EngineError with every message the validation layer sent since the last call.
  void check_validation(const std::string& during);

 private:
  std::uint32_t memory_type(std::uint32_t bits, VkMemoryPropertyFlags want) const;
  void* library_ = nullptr;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkPhysicalDeviceMemoryProperties memory_{};
};

VKAPI_ATTR VkBool32 VKAPI_CALL on_validation(VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
                                             const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* list = static_cast<std::vector<std::string>*>(user);
  if (list->size() < 20) list->push_back(data && data->pMessage ? data->pMessage : "(no message)");
  return VK_FALSE;
}

VulkanEngine::VulkanEngine(const Config& c, const EngineOptions& o) : options(o) {
  config_ = c;
  if (c.driver != "lavapipe") throw EngineError("vulkan: unknown driver '" + c.driver + "' (lavapipe)");
  library_ = ::dlopen("libvulkan.so.1", RTLD_NOW | RTLD_LOCAL);
  if (!library_)
    throw EngineError(std::string("vulkan: cannot load the Vulkan loader libvulkan.so.1 (Debian package libvulkan1): ") +
                      ::dlerror());
  vk.vkGetInstanceProcAddr = reinterpret_cast<PFN_vkGetInstanceProcAddr>(::dlsym(library_, "vkGetInstanceProcAddr"));
  if (!vk.vkGetInstanceProcAddr) throw EngineError("vulkan: libvulkan.so.1 has no vkGetInstanceProcAddr");
  auto global = [&](const char* name) {
    auto f = vk.vkGetInstanceProcAddr(VK_NULL_HANDLE, name);
    if (!f) throw EngineError(std::string("vulkan: the loader has no ") + name);
    return f;
  };
  vk.vkCreateInstance = reinterpret_cast<PFN_vkCreateInstance>(global("vkCreateInstance"));
  vk.vkEnumerateInstanceLayerProperties =
      reinterpret_cast<PFN_vkEnumerateInstanceLayerProperties>(global("vkEnumerateInstanceLayerProperties"));

  auto env_on = [](const char* name) {
    const char* v = std::getenv(name);
    return v && *v && std::string(v) != "0";
  };
  const bool validate_api = env_on("SHADEBOOK_VULKAN_VALIDATION");
  misuse = env_on("SHADEBOOK_VULKAN_TEST_MISUSE");
  std::vector<const char*> layers, extensions;
  if (validate_api) {
    std::uint32_t n = 0;
    check(vk.vkEnumerateInstanceLayerProperties(&n, nullptr), "vkEnumerateInstanceLayerProperties");
    std::vector<VkLayerProperties> have(n);
    check(vk.vkEnumerateInstanceLayerProperties(&n, have.data()), "vkEnumerateInstanceLayerProperties");
    if (std::none_of(have.begin(), have.end(), [](const VkLayerProperties& l) {
          return std::strcmp(l.layerName, "VK_LAYER_KHRONOS_validation") == 0;
        }))
      throw EngineError(
          "vulkan: SHADEBOOK_VULKAN_VALIDATION is set but VK_LAYER_KHRONOS_validation is not installed (Debian "
          "package vulkan-validationlayers)");
    layers.push_back("VK_LAYER_KHRONOS_validation");
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "shadebook check";
  app.apiVersion = VK_API_VERSION_1_1;
  VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ici.pApplicationInfo = &app;
  ici.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
  ici.ppEnabledLayerNames = layers.data();
  ici.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
  ici.ppEnabledExtensionNames = extensions.data();
  VkDebugUtilsMessengerCreateInfoEXT mci{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  mci.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  mci.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
  mci.pfnUserCallback = on_validation;
  mci.pUserData = &validation;
  if (validate_api) ici.pNext = &mci;  // instance creation and destruction are validated too
  check(vk.vkCreateInstance(&ici, nullptr, &instance_), "vkCreateInstance (a headless instance, Vulkan 1.1)");
  auto inst = [&](const char* name) {
    auto f = vk.vkGetInstanceProcAddr(instance_, name);
    if (!f) throw EngineError(std::string("vulkan: the instance has no ") + name);
    return f;
  };
#define SB_VK_LOAD(n) vk.n = reinterpret_cast<PFN_##n>(inst(#n));
  SB_VK_INSTANCE_FUNCTIONS(SB_VK_LOAD)
#undef SB_VK_LOAD
  if (validate_api) {
    vk.vkCreateDebugUtilsMessengerEXT = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(inst("vkCreateDebugUtilsMessengerEXT"));
    vk.vkDestroyDebugUtilsMessengerEXT =
        reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(inst("vkDestroyDebugUtilsMessengerEXT"));
    check(vk.vkCreateDebugUtilsMessengerEXT(instance_, &mci, nullptr, &messenger_), "vkCreateDebugUtilsMessengerEXT");
  }

  // The lavapipe device: Mesa's CPU device, "llvmpipe (LLVM ...)".
  std::uint32_t count = 0;
  check(vk.vkEnumeratePhysicalDevices(instance_, &count, nullptr), "vkEnumeratePhysicalDevices");
  std::vector<VkPhysicalDevice> devices(count);
  check(vk.vkEnumeratePhysicalDevices(instance_, &count, devices.data()), "vkEnumeratePhysicalDevices");
  std::string seen;
  VkPhysicalDeviceProperties props{};
  for (VkPhysicalDevice d : devices) {
    VkPhysicalDeviceProperties p;
    vk.vkGetPhysicalDeviceProperties(d, &p);
    seen += (seen.empty() ? "" : ", ") + std::string(p.deviceName);
    if (p.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU && std::strncmp(p.deviceName, "llvmpipe", 8) == 0 && !physical_) {
      physical_ = d;
      props = p;
    }
  }
  if (!physical_)
    throw EngineError("vulkan: no lavapipe device (Debian package mesa-vulkan-drivers) among the " +
                      std::to_string(count) + " Vulkan devices" + (seen.empty() ? "" : ": " + seen));
  limits = props.limits;
  vk.vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  if (props.apiVersion >= VK_API_VERSION_1_2) props2.pNext = &driver;
  vk.vkGetPhysicalDeviceProperties2(physical_, &props2);
  info.platform = validate_api ? "lavapipe + VK_LAYER_KHRONOS_validation" : "lavapipe";
  info.renderer = props.deviceName;
  info.version = "Vulkan " + version_text(props.apiVersion) +
                 (driver.driverInfo[0] ? std::string(" (") + driver.driverName + ", " + driver.driverInfo + ")" : "");

  VkFormatProperties fp;
  vk.vkGetPhysicalDeviceFormatProperties(physical_, kFormat, &fp);
  const VkFormatFeatureFlags need = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT |
                                    VK_FORMAT_FEATURE_TRANSFER_SRC_BIT | VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
  if ((fp.optimalTilingFeatures & need) != need)
    throw EngineError("vulkan: " + info.renderer + " cannot sample, render to and copy R32G32B32A32_SFLOAT images");

  std::uint32_t nq = 0;
  vk.vkGetPhysicalDeviceQueueFamilyProperties(physical_, &nq, nullptr);
  std::vector<VkQueueFamilyProperties> families(nq);
  vk.vkGetPhysicalDeviceQueueFamilyProperties(physical_, &nq, families.data());
  bool found = false;
  for (std::uint32_t i = 0; i < nq && !found; ++i)
    if ((families[i].queueFlags & (VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT)) == (VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT)) {
      family = i;
      found = true;
    }
  if (!found) throw EngineError("vulkan: " + info.renderer + " has no queue for both graphics and compute");
  const float priority = 1.f;
  VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = family;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  check(vk.vkCreateDevice(physical_, &dci, nullptr, &device), "vkCreateDevice (" + info.renderer + ")");
  auto dev = [&](const char* name) {
    auto f = vk.vkGetDeviceProcAddr(device, name);
    if (!f) throw EngineError(std::string("vulkan: the device has no ") + name);
    return f;
  };
#define SB_VK_LOAD(n) vk.n = reinterpret_cast<PFN_##n>(dev(#n));
  SB_VK_DEVICE_FUNCTIONS(SB_VK_LOAD)
#undef SB_VK_LOAD
  vk.vkGetDeviceQueue(device, family, 0, &queue);
  check_validation("creating the instance and the device");
}

VulkanEngine::~VulkanEngine() {
  if (!lost && device) {
    vk.vkDeviceWaitIdle(device);
    vk.vkDestroyDevice(device, nullptr);
  }
  if (!lost && messenger_) vk.vkDestroyDebugUtilsMessengerEXT(instance_, messenger_, nullptr);
  if (!lost && instance_) vk.vkDestroyInstance(instance_, nullptr);
  // The loader stays loaded: the driver's threads may outlive vkDestroyDevice by a moment.
}

void VulkanEngine::check_validation(const std::string& during) {
  if (validation.empty()) return;
  std::string all;
  for (const auto& m : validation) all += "\n  " + m;
  validation.clear();
  throw EngineError("vulkan: the validation layer reported, " + during + ":" + all);
}

std::uint32_t VulkanEngine::memory_type(std::uint32_t bits, VkMemoryPropertyFlags want) const {
  for (std::uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
    if ((bits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & want) == want) return i;
  throw EngineError("vulkan: " + info.renderer + " has no memory type with the properties needed (" + std::to_string(want) + ")");
}

void VulkanEngine::misuse_the_api() {
  VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bci.size = 64;
  bci.usage = 0;  // invalid: usage must not be 0
  bci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer b = VK_NULL_HANDLE;
  if (vk.vkCreateBuffer(device, &bci, nullptr, &b) == VK_SUCCESS) vk.vkDestroyBuffer(device, b, nullptr);
}

Buffer VulkanEngine::make_buffer(VkDeviceSize size, VkBufferUsageFlags usage, Cleanup& c) {
  Buffer b;
  b.size = size;
  VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bci.size = size;
  bci.usage = usage;
  bci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  check(vk.vkCreateBuffer(device, &bci, nullptr, &b.buffer), "vkCreateBuffer");
  c.add([this, x = b.buffer] { vk.vkDestroyBuffer(device, x, nullptr); });
  VkMemoryRequirements req;
  vk.vkGetBufferMemoryRequirements(device, b.buffer, &req);
  VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  mai.allocationSize = req.size;
  mai.memoryTypeIndex = memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  check(vk.vkAllocateMemory(device, &mai, nullptr, &b.memory), "vkAllocateMemory (a buffer)");
  c.add([this, x = b.memory] { vk.vkFreeMemory(device, x, nullptr); });
  check(vk.vkBindBufferMemory(device, b.buffer, b.memory, 0), "vkBindBufferMemory");
  check(vk.vkMapMemory(device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped), "vkMapMemory");
  c.add([this, x = b.memory] { vk.vkUnmapMemory(device, x); });
  return b;
}

Image VulkanEngine::make_image(std::uint32_t w, std::uint32_t h, VkImageUsageFlags usage, Cleanup& c) {
  Image im;
  VkImageCreateInfo ici{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ici.imageType = VK_IMAGE_TYPE_2D;
  ici.format = kFormat;
  ici.extent = {w, h, 1};
  ici.mipLevels = 1;
  ici.arrayLayers = 1;
  ici.samples = VK_SAMPLE_COUNT_1_BIT;
  ici.tiling = VK_IMAGE_TILING_OPTIMAL;
  ici.usage = usage;
  ici.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ici.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  check(vk.vkCreateImage(device, &ici, nullptr, &im.image), "vkCreateImage (" + std::to_string(w) + "x" + std::to_string(h) + " RGBA32F)");
  c.add([this, x = im.image] { vk.vkDestroyImage(device, x, nullptr); });
  VkMemoryRequirements req;
  vk.vkGetImageMemoryRequirements(device, im.image, &req);
  VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  mai.allocationSize = req.size;
  mai.memoryTypeIndex = memory_type(req.memoryTypeBits, 0);
  check(vk.vkAllocateMemory(device, &mai, nullptr, &im.memory), "vkAllocateMemory (an image)");
  c.add([this, x = im.memory] { vk.vkFreeMemory(device, x, nullptr); });
  check(vk.vkBindImageMemory(device, im.image, im.memory, 0), "vkBindImageMemory");
  VkImageViewCreateInfo vci{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vci.image = im.image;
  vci.viewType = VK_IMAGE_VIEW_TYPE_2D;
  vci.format = kFormat;
  vci.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  check(vk.vkCreateImageView(device, &vci, nullptr, &im.view), "vkCreateImageView");
  c.add([this, x = im.view] { vk.vkDestroyImageView(device, x, nullptr); });
  return im;
}

// One target (vk450) in one stage: pipelines per function and pass, and what they run with.
class VulkanSession : public Session {
 public:
  VulkanSession(VulkanEngine& e, Stage s);
  ~VulkanSession() override;
  void compile(const Function& fn, const StructTable& structs) override;
  std::vector<float> run(const Function& fn, const StructTable& structs, const std::vector<float>& inputs,
                         std::size_t count) override;
  using Session::run;
  std::vector<float> run(const Function& fn, const StructTable& structs, const Kernel& k, const std::vector<float>& inputs,
                         std::size_t count) override;
  const Timings& timings() const override { return timings_; }
  void reset_timings() override { timings_ = {}; }

 private:
  struct Program {
    KernelText text;
    VkPipeline pipeline = VK_NULL_HANDLE;
    VkRenderPass pass = VK_NULL_HANDLE;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
  };
  Program& program(const Function& fn, const StructTable& structs, int pass);
  VkShaderModule module(const std::string& text, const pp::SourceMap& map, VkShaderStageFlagBits stage,
                        const std::string& what, Cleanup& c);
  VkShaderModule module(const compile::Spirv& spv, const std::string& what, Cleanup& c);
  // The layout a pipeline binds: an HLSL fragment kernel reads its inputs from a storage buffer
  // (binding 0) where the GLSL one samples an image.
  VkPipelineLayout layout_for_kernel() const { return hlsl_ && stage_ == Stage::frag ? hlsl_layout_ : layout_; }
  void submit(const std::string& what);
  std::vector<float> run_compute(const Function& fn, const StructTable& structs, const std::vector<float>& inputs,
                                 std::size_t count);
  std::vector<float> run_graphics(const Function& fn, const StructTable& structs, const std::vector<float>& inputs,
                                  std::size_t count);

  VulkanEngine& e_;
  const Vk& vk_;
  Stage stage_;
  Grid grid_;
  Flattener flattener_;
  Timings timings_;
  Cleanup keep_;  // the session's own objects, destroyed with it
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout hlsl_set_layout_ = VK_NULL_HANDLE;  // frag: binding 0 a storage buffer
  VkPipelineLayout hlsl_layout_ = VK_NULL_HANDLE;
  const HlslSource* hlsl_ = nullptr;  // during run_hlsl
  VkDescriptorPool descriptors_ = VK_NULL_HANDLE;
  VkSampler sampler_ = VK_NULL_HANDLE;
  std::vector<Image> targets_;       // four W x H colour attachments (frag, vert)
  Buffer vertices_{};                // the triangle (frag) or one point per sample (vert)
  std::map<std::string, std::unique_ptr<Program>> programs_;
  Cleanup programs_cleanup_;         // the programs' pipelines, before the layouts they use
};

VulkanSession::VulkanSession(VulkanEngine& e, Stage s)
    : e_(e), vk_(e.vk), stage_(s), grid_(e.options.grid), flattener_(e.options.glsl_root), keep_(e.lost),
      programs_cleanup_(e.lost) {
  info_ = e.info;
  VkDevice d = e_.device;
  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = e_.family;
  check(vk_.vkCreateCommandPool(d, &pci, nullptr, &pool_), "vkCreateCommandPool");
  keep_.add([this, d] { vk_.vkDestroyCommandPool(d, pool_, nullptr); });
  VkCommandBufferAllocateInfo cai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  cai.commandPool = pool_;
  cai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cai.commandBufferCount = 1;
  check(vk_.vkAllocateCommandBuffers(d, &cai, &cmd_), "vkAllocateCommandBuffers");
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  check(vk_.vkCreateFence(d, &fci, nullptr, &fence_), "vkCreateFence");
  keep_.add([this, d] { vk_.vkDestroyFence(d, fence_, nullptr); });

  // comp: binding 0 the inputs, 1 the results (storage buffers); frag and vert: binding 0 the
  // inputs' image, sampled in the vertex or fragment kernel.
  const bool compute = s == Stage::comp;
  VkDescriptorSetLayoutBinding bindings[2]{};
  for (std::uint32_t i = 0; i < 2; ++i) {
    bindings[i].binding = i;
    bindings[i].descriptorCount = 1;
    bindings[i].descriptorType = compute ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER : VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    bindings[i].stageFlags = compute ? VK_SHADER_STAGE_COMPUTE_BIT : VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  }
  VkDescriptorSetLayoutCreateInfo lci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  lci.bindingCount = compute ? 2 : 1;
  lci.pBindings = bindings;
  check(vk_.vkCreateDescriptorSetLayout(d, &lci, nullptr, &set_layout_), "vkCreateDescriptorSetLayout");
  keep_.add([this, d] { vk_.vkDestroyDescriptorSetLayout(d, set_layout_, nullptr); });
  VkPipelineLayoutCreateInfo plci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  plci.setLayoutCount = 1;
  plci.pSetLayouts = &set_layout_;
  check(vk_.vkCreatePipelineLayout(d, &plci, nullptr, &layout_), "vkCreatePipelineLayout");
  keep_.add([this, d] { vk_.vkDestroyPipelineLayout(d, layout_, nullptr); });
  // The fragment stage's pool holds a storage buffer too, for the HLSL kernels' inputs.
  const VkDescriptorPoolSize ps[2] = {{bindings[0].descriptorType, 2}, {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2}};
  VkDescriptorPoolCreateInfo dpci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpci.maxSets = 1;
  dpci.poolSizeCount = s == Stage::frag ? 2 : 1;
  dpci.pPoolSizes = ps;
  check(vk_.vkCreateDescriptorPool(d, &dpci, nullptr, &descriptors_), "vkCreateDescriptorPool");
  keep_.add([this, d] { vk_.vkDestroyDescriptorPool(d, descriptors_, nullptr); });
  if (s == Stage::frag) {
    VkDescriptorSetLayoutBinding b{};
    b.binding = 0;
    b.descriptorCount = 1;
    b.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    b.stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT;
    VkDescriptorSetLayoutCreateInfo hci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    hci.bindingCount = 1;
    hci.pBindings = &b;
    check(vk_.vkCreateDescriptorSetLayout(d, &hci, nullptr, &hlsl_set_layout_), "vkCreateDescriptorSetLayout (HLSL)");
    keep_.add([this, d] { vk_.vkDestroyDescriptorSetLayout(d, hlsl_set_layout_, nullptr); });
    VkPipelineLayoutCreateInfo hpl{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    hpl.setLayoutCount = 1;
    hpl.pSetLayouts = &hlsl_set_layout_;
    check(vk_.vkCreatePipelineLayout(d, &hpl, nullptr, &hlsl_layout_), "vkCreatePipelineLayout (HLSL)");
    keep_.add([this, d] { vk_.vkDestroyPipelineLayout(d, hlsl_layout_, nullptr); });
  }
  if (!compute) {
    VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sci.magFilter = sci.minFilter = VK_FILTER_NEAREST;
    sci.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sci.maxLod = 0.f;
    check(vk_.vkCreateSampler(d, &sci, nullptr, &sampler_), "vkCreateSampler");
    keep_.add([this, d] { vk_.vkDestroySampler(d, sampler_, nullptr); });
    const auto W = static_cast<std::uint32_t>(grid_.width), H = static_cast<std::uint32_t>(grid_.height);
    for (int i = 0; i < 4; ++i)
      targets_.push_back(e_.make_image(W, H, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, keep_));
    if (s == Stage::vert) {
      const std::vector<float> points = staging::point_vertices(grid_);
      vertices_ = e_.make_buffer(points.size() * sizeof(float), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, keep_);
      std::memcpy(vertices_.mapped, points.data(), points.size() * sizeof(float));
    } else {
      vertices_ = e_.make_buffer(sizeof staging::kTriangle, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, keep_);
      std::memcpy(vertices_.mapped, staging::kTriangle, sizeof staging::kTriangle);
    }
  }
  e_.check_validation("creating a " + std::string(stage_name(s)) + " session");
}

VulkanSession::~VulkanSession() {
  if (!e_.lost) vk_.vkDeviceWaitIdle(e_.device);
  programs_cleanup_.run();
  keep_.run();
}

VkShaderModule VulkanSession::module(const std::string& text, const pp::SourceMap& map, VkShaderStageFlagBits stage,
                                     const std::string& what, Cleanup& c) {
  compile::Spirv spv = compile::spirv_for_vulkan(text, map, validator_stage(stage), what);
  if (!spv.ok()) {
    std::string log;
    for (const auto& d : spv.diagnostics) log += pp::format(d);
    throw CompileError(what + " does not compile to SPIR-V (glslang, Vulkan client):\n" + log);
  }
  return module(spv, what, c);
}

VkShaderModule VulkanSession::module(const compile::Spirv& spv, const std::string& what, Cleanup& c) {
  VkShaderModuleCreateInfo mci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  mci.codeSize = spv.words.size() * sizeof(std::uint32_t);
  mci.pCode = spv.words.data();
  VkShaderModule m = VK_NULL_HANDLE;
  check(vk_.vkCreateShaderModule(e_.device, &mci, nullptr, &m), "vkCreateShaderModule (" + what + ")");
  c.add([this, m] { vk_.vkDestroyShaderModule(e_.device, m, nullptr); });
  return m;
}

VulkanSession::Program& VulkanSession::program(const Function& fn, const StructTable& structs, int pass) {
  std::string key = fn.file + "|" + fn.sig.key() + "|" + std::to_string(pass);
  // HLSL: the text is the program's identity (shader models whose texts are the same share it).
  if (hlsl_) key += "|hlsl " + hlsl_->function + "|" + hlsl_->source;
  if (auto it = programs_.find(key); it != programs_.end()) return *it->second;
  const auto t0 = Clock::now();
  auto p = std::make_unique<Program>();
  FlatKernel flat;
  if (hlsl_) {
    p->text = generate_hlsl(fn, structs, hlsl_->source, hlsl_->function, stage_, grid_, pass);
  } else {
    p->text = generate(fn, structs, pp::Target::vk450, stage_, grid_, pass, Dialect::gl,
                       find_kernel_source(e_.options.sources, fn, pp::Target::vk450));
    flat = flattener_.flatten(fn, p->text, pp::Target::vk450, stage_, pass);
  }
  const auto t1 = Clock::now();
  timings_.generate += std::chrono::duration<double>(t1 - t0).count();
  const std::string what = std::string(stage_name(stage_)) +
                           (hlsl_ ? " HLSL kernel of " + fn.sig.display() + " (shader model " + hlsl_->model + ")"
                                  : " kernel of " + fn.sig.display() + " for vk450");
  VkDevice d = e_.device;
  Cleanup modules(e_.lost);  // shader modules: only until the pipeline is made
  const VkShaderStageFlagBits kernel_stage = vk_stage(stage_);
  VkShaderModule kernel = VK_NULL_HANDLE;
  if (hlsl_) {
    // glslang's HLSL front end, for Vulkan (its own client for HLSL), the SPIR-V validator after it.
    compile::Spirv spv = compile::spirv_from_hlsl(p->text.wrapper, validator_stage(kernel_stage), "<" + what + ">");
    if (!spv.ok()) {
      std::string log;
      for (const auto& dg : spv.diagnostics) log += pp::format(dg);
      throw CompileError(what + " does not compile to SPIR-V (glslang's HLSL front end):\n" + log);
    }
    kernel = module(spv, what, modules);
  } else {
    kernel = module(flat.text, flat.map, kernel_stage, what, modules);
  }
  if (stage_ == Stage::comp) {
    VkComputePipelineCreateInfo cci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    cci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, kernel, "main", nullptr};
    cci.layout = layout_for_kernel();
    check(vk_.vkCreateComputePipelines(d, VK_NULL_HANDLE, 1, &cci, nullptr, &p->pipeline), "vkCreateComputePipelines (" + what + ")");
  } else {
    // The harness's other shader: the vertex shader of the fragment stage, the fragment shader
    // of the vertex stage.
    const VkShaderStageFlagBits other_stage = stage_ == Stage::vert ? VK_SHADER_STAGE_FRAGMENT_BIT : VK_SHADER_STAGE_VERTEX_BIT;
    VkShaderModule other = module(p->text.other, pp::SourceMap{}, other_stage, "the harness's shader for " + what, modules);
    const auto chunks = static_cast<std::uint32_t>(p->text.chunks);
    std::vector<VkAttachmentDescription> att(chunks);
    std::vector<VkAttachmentReference> refs(chunks);
    for (std::uint32_t i = 0; i < chunks; ++i) {
      att[i] = {0,
                kFormat,
                VK_SAMPLE_COUNT_1_BIT,
                VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                VK_ATTACHMENT_STORE_OP_STORE,
                VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                VK_ATTACHMENT_STORE_OP_DONT_CARE,
                VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};
      refs[i] = {i, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    }
    VkSubpassDescription sub{};
    sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    sub.colorAttachmentCount = chunks;
    sub.pColorAttachments = refs.data();
    VkRenderPassCreateInfo rci{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    rci.attachmentCount = chunks;
    rci.pAttachments = att.data();
    rci.subpassCount = 1;
    rci.pSubpasses = &sub;
    check(vk_.vkCreateRenderPass(d, &rci, nullptr, &p->pass), "vkCreateRenderPass (" + std::to_string(chunks) + " RGBA32F targets)");
    programs_cleanup_.add([this, d, x = p->pass] { vk_.vkDestroyRenderPass(d, x, nullptr); });
    std::vector<VkImageView> views;
    for (std::uint32_t i = 0; i < chunks; ++i) views.push_back(targets_[i].view);
    VkFramebufferCreateInfo fci{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    fci.renderPass = p->pass;
    fci.attachmentCount = chunks;
    fci.pAttachments = views.data();
    fci.width = static_cast<std::uint32_t>(grid_.width);
    fci.height = static_cast<std::uint32_t>(grid_.height);
    fci.layers = 1;
    check(vk_.vkCreateFramebuffer(d, &fci, nullptr, &p->framebuffer), "vkCreateFramebuffer");
    programs_cleanup_.add([this, d, x = p->framebuffer] { vk_.vkDestroyFramebuffer(d, x, nullptr); });

    VkPipelineShaderStageCreateInfo stages[2] = {
        {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, kernel_stage, kernel, "main", nullptr},
        {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, other_stage, other, "main", nullptr}};
    // Every attribute the generator declares is a vec2 (the GL executor's glVertexAttribPointer
    // reads the same vertices): position, then the texel a point fetches.
    const auto nattr = static_cast<std::uint32_t>(p->text.attributes.size());
    VkVertexInputBindingDescription vb{0, 8 * nattr, VK_VERTEX_INPUT_RATE_VERTEX};
    std::vector<VkVertexInputAttributeDescription> va;
    for (std::uint32_t i = 0; i < nattr; ++i) va.push_back({i, 0, VK_FORMAT_R32G32_SFLOAT, 8 * i});
    VkPipelineVertexInputStateCreateInfo vis{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vis.vertexBindingDescriptionCount = 1;
    vis.pVertexBindingDescriptions = &vb;
    vis.vertexAttributeDescriptionCount = nattr;
    vis.pVertexAttributeDescriptions = va.data();
    VkPipelineInputAssemblyStateCreateInfo ias{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    ias.topology = stage_ == Stage::vert ? VK_PRIMITIVE_TOPOLOGY_POINT_LIST : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo vps{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    vps.viewportCount = 1;
    vps.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    rs.polygonMode = VK_POLYGON_MODE_FILL;
    rs.cullMode = VK_CULL_MODE_NONE;
    rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    rs.lineWidth = 1.f;
    VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    std::vector<VkPipelineColorBlendAttachmentState> blend(chunks);
    for (auto& b : blend)
      b.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    VkPipelineColorBlendStateCreateInfo cbs{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    cbs.attachmentCount = chunks;
    cbs.pAttachments = blend.data();
    const VkDynamicState dyn[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    ds.dynamicStateCount = 2;
    ds.pDynamicStates = dyn;
    VkGraphicsPipelineCreateInfo gci{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    gci.stageCount = 2;
    gci.pStages = stages;
    gci.pVertexInputState = &vis;
    gci.pInputAssemblyState = &ias;
    gci.pViewportState = &vps;
    gci.pRasterizationState = &rs;
    gci.pMultisampleState = &ms;
    gci.pColorBlendState = &cbs;
    gci.pDynamicState = &ds;
    gci.layout = layout_for_kernel();
    gci.renderPass = p->pass;
    check(vk_.vkCreateGraphicsPipelines(d, VK_NULL_HANDLE, 1, &gci, nullptr, &p->pipeline),
          "vkCreateGraphicsPipelines (" + what + ")");
  }
  programs_cleanup_.add([this, d, x = p->pipeline] { vk_.vkDestroyPipeline(d, x, nullptr); });
  modules.run();
  e_.check_validation("creating the pipeline of the " + what);
  timings_.compile += std::chrono::duration<double>(Clock::now() - t1).count();
  ++timings_.programs;
  auto& ref = *p;
  programs_[key] = std::move(p);
  return ref;
}

void VulkanSession::compile(const Function& fn, const StructTable& structs) {
  const int n = passes(layout_of(fn.sig, structs), pp::Target::vk450, stage_);
  for (int pass = 0; pass < n; ++pass) program(fn, structs, pass);
}

// Submits the recorded command buffer and waits for it, at most the engine's kernel timeout.
void VulkanSession::submit(const std::string& what) {
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd_;
  check(vk_.vkQueueSubmit(e_.queue, 1, &si, fence_), "vkQueueSubmit (" + what + ")");
  const auto timeout = static_cast<std::uint64_t>(e_.options.kernel_timeout_s) * 1000000000ull;
  const VkResult r = vk_.vkWaitForFences(e_.device, 1, &fence_, VK_TRUE, timeout);
  if (r == VK_TIMEOUT) {
    e_.lost = true;  // nothing it holds may be destroyed or used while the work may still run
    throw EngineError("vulkan: " + what + " did not finish within " + std::to_string(e_.options.kernel_timeout_s) +
                      " s (vkWaitForFences: VK_TIMEOUT); the device is abandoned");
  }
  check(r, "vkWaitForFences (" + what + ")");
  check(vk_.vkResetFences(e_.device, 1, &fence_), "vkResetFences");
}

std::vector<float> VulkanSession::run(const Function& fn, const StructTable& structs, const std::vector<float>& inputs,
                                      std::size_t count) {
  if (e_.lost) throw EngineError("vulkan: the device was abandoned after a submission that never finished");
  timings_.samples += count;
  auto out = stage_ == Stage::comp ? run_compute(fn, structs, inputs, count) : run_graphics(fn, structs, inputs, count);
  if (e_.misuse) e_.misuse_the_api();
  e_.check_validation("running the " + std::string(stage_name(stage_)) + " kernel of " + fn.sig.display());
  return out;
}

std::vector<float> VulkanSession::run(const Function& fn, const StructTable& structs, const Kernel& k,
                                      const std::vector<float>& inputs, std::size_t count) {
  if (k.language != "hlsl") return Session::run(fn, structs, k, inputs, count);
  if (std::string why = hlsl_stage_unsupported(stage_); !why.empty()) throw EngineError(why);
  const HlslSource src{k.text, k.function, k.variant};
  struct Reset {
    const HlslSource*& p;
    ~Reset() { p = nullptr; }
  } reset{hlsl_};
  hlsl_ = &src;
  return run(fn, structs, inputs, count);
}

std::vector<float> VulkanSession::run_compute(const Function& fn, const StructTable& structs,
                                              const std::vector<float>& inputs, std::size_t count) {
  const staging::Sizes z(layout_of(fn.sig, structs), grid_);
  Program& p = program(fn, structs, 0);
  auto t0 = Clock::now();
  auto lap = [&](double& into) {
    const auto now = Clock::now();
    into += std::chrono::duration<double>(now - t0).count();
    t0 = now;
  };
  // As many samples per dispatch as the device's group count allows (lavapipe: all of them).
  const std::size_t max_groups = std::max<std::uint32_t>(1, e_.limits.maxComputeWorkGroupCount[0]);
  const std::size_t batch = std::min<std::size_t>(std::max<std::size_t>(count, 1), max_groups * kComputeGroup);
  const std::size_t padded = (batch + kComputeGroup - 1) / kComputeGroup * kComputeGroup;  // every invocation has its element
  Cleanup c(e_.lost);
  Buffer in = e_.make_buffer(padded * z.in_chunks * 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, c);
  Buffer res = e_.make_buffer(std::max<std::size_t>(1, padded * z.out_chunks) * 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, c);
  check(vk_.vkResetDescriptorPool(e_.device, descriptors_, 0), "vkResetDescriptorPool");
  VkDescriptorSet set = VK_NULL_HANDLE;
  VkDescriptorSetAllocateInfo dai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  dai.descriptorPool = descriptors_;
  dai.descriptorSetCount = 1;
  dai.pSetLayouts = &set_layout_;
  check(vk_.vkAllocateDescriptorSets(e_.device, &dai, &set), "vkAllocateDescriptorSets");
  VkDescriptorBufferInfo bi[2] = {{in.buffer, 0, VK_WHOLE_SIZE}, {res.buffer, 0, VK_WHOLE_SIZE}};
  VkWriteDescriptorSet w[2]{};
  for (std::uint32_t i = 0; i < 2; ++i) {
    w[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w[i].dstSet = set;
    w[i].dstBinding = i;
    w[i].descriptorCount = 1;
    w[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    w[i].pBufferInfo = &bi[i];
  }
  vk_.vkUpdateDescriptorSets(e_.device, 2, w, 0, nullptr);
  std::vector<float> out(count * z.out_floats), elements(padded * z.in_chunks * 4);
  lap(timings_.upload);
  for (std::size_t base = 0; base < count; base += batch) {
    const std::size_t n = std::min(batch, count - base);
    staging::pack_elements(inputs, base, n, z.in_floats, z.in_chunks, elements);
    std::memcpy(in.mapped, elements.data(), elements.size() * sizeof(float));
    lap(timings_.upload);
    VkCommandBufferBeginInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    cbi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    check(vk_.vkBeginCommandBuffer(cmd_, &cbi), "vkBeginCommandBuffer");
    vk_.vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
    vk_.vkCmdBindDescriptorSets(cmd_, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set, 0, nullptr);
    // The groups this batch fills (a short last batch costs what it holds).
    vk_.vkCmdDispatch(cmd_, static_cast<std::uint32_t>((n + kComputeGroup - 1) / kComputeGroup), 1, 1);
    VkMemoryBarrier mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_HOST_READ_BIT};
    vk_.vkCmdPipelineBarrier(cmd_, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &mb, 0, nullptr, 0,
                             nullptr);
    check(vk_.vkEndCommandBuffer(cmd_), "vkEndCommandBuffer");
    submit("the compute kernel of " + fn.sig.display());
    lap(timings_.execute);
    staging::unpack_elements(res.floats(), base, n, z.out_chunks, z.out_floats, out);
    lap(timings_.readback);
  }
  return out;
}

std::vector<float> VulkanSession::run_graphics(const Function& fn, const StructTable& structs,
                                               const std::vector<float>& inputs, std::size_t count) {
  const Layout l = layout_of(fn.sig, structs);
  const staging::Sizes z(l, grid_);
  const int npass = passes(l, pp::Target::vk450, stage_);
  for (int pass = 0; pass < npass; ++pass) program(fn, structs, pass);  // compile time apart from the draws
  auto t0 = Clock::now();
  auto lap = [&](double& into) {
    const auto now = Clock::now();
    into += std::chrono::duration<double>(now - t0).count();
    t0 = now;
  };
  const auto W = static_cast<std::uint32_t>(grid_.width), H = static_cast<std::uint32_t>(grid_.height);
  const auto rows_in = static_cast<std::uint32_t>(H * z.in_chunks);
  Cleanup c(e_.lost);
  // GLSL: the inputs in a sampled image, from a staging buffer; HLSL (fragment): in a storage
  // buffer the kernel reads (sample s's chunks at elements s * in_chunks ..).
  const bool buffer_in = hlsl_ != nullptr;
  Image input{};
  if (!buffer_in) input = e_.make_image(W, rows_in, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, c);
  Buffer texels = e_.make_buffer(VkDeviceSize{W} * rows_in * 16,
                                 buffer_in ? VK_BUFFER_USAGE_STORAGE_BUFFER_BIT : VK_BUFFER_USAGE_TRANSFER_SRC_BIT, c);
  Buffer results = e_.make_buffer(VkDeviceSize{W} * H * 16 * std::max<std::size_t>(1, z.out_chunks),
                                  VK_BUFFER_USAGE_TRANSFER_DST_BIT, c);
  check(vk_.vkResetDescriptorPool(e_.device, descriptors_, 0), "vkResetDescriptorPool");
  VkDescriptorSet set = VK_NULL_HANDLE;
  VkDescriptorSetAllocateInfo dai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  dai.descriptorPool = descriptors_;
  dai.descriptorSetCount = 1;
  dai.pSetLayouts = buffer_in ? &hlsl_set_layout_ : &set_layout_;
  check(vk_.vkAllocateDescriptorSets(e_.device, &dai, &set), "vkAllocateDescriptorSets");
  VkDescriptorImageInfo ii{sampler_, input.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkDescriptorBufferInfo bi{texels.buffer, 0, VK_WHOLE_SIZE};
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = set;
  w.dstBinding = 0;
  w.descriptorCount = 1;
  w.descriptorType = buffer_in ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER : VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  if (buffer_in) w.pBufferInfo = &bi;
  else w.pImageInfo = &ii;
  vk_.vkUpdateDescriptorSets(e_.device, 1, &w, 0, nullptr);
  const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  auto image_barrier = [&](VkImage im, VkImageLayout from, VkImageLayout to, VkAccessFlags src, VkAccessFlags dst,
                           VkPipelineStageFlags src_stage, VkPipelineStageFlags dst_stage) {
    VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    b.srcAccessMask = src;
    b.dstAccessMask = dst;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = im;
    b.subresourceRange = range;
    vk_.vkCmdPipelineBarrier(cmd_, src_stage, dst_stage, 0, 0, nullptr, 0, nullptr, 1, &b);
  };
  const VkPipelineStageFlags shaders = VK_PIPELINE_STAGE_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
  std::vector<float> out(count * z.out_floats), packed(z.per_draw * z.in_chunks * 4);
  const bool points = stage_ == Stage::vert;
  lap(timings_.upload);
  for (std::size_t base = 0; base < count; base += z.per_draw) {
    const std::size_t n = std::min(z.per_draw, count - base);
    // Only the rows this batch fills: a short last batch costs what it holds.
    const auto rows = static_cast<std::uint32_t>(staging::rows_for(n, grid_));
    if (buffer_in) staging::pack_elements(inputs, base, n, z.in_floats, z.in_chunks, packed);
    else staging::pack_texture(inputs, base, n, z.in_floats, z.in_chunks, grid_, packed);
    std::memcpy(texels.mapped, packed.data(), packed.size() * sizeof(float));
    lap(timings_.upload);
    VkCommandBufferBeginInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    cbi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    check(vk_.vkBeginCommandBuffer(cmd_, &cbi), "vkBeginCommandBuffer");
    if (!buffer_in) {
      // The inputs: staging buffer to the image (its previous contents discarded), then sampled.
      image_barrier(input.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
                    VK_ACCESS_TRANSFER_WRITE_BIT, shaders, VK_PIPELINE_STAGE_TRANSFER_BIT);
      VkBufferImageCopy up{};
      up.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
      up.imageExtent = {W, rows_in, 1};
      vk_.vkCmdCopyBufferToImage(cmd_, texels.buffer, input.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &up);
      image_barrier(input.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                    VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, shaders);
    }
    for (int pass = 0; pass < npass; ++pass) {
      Program& p = program(fn, structs, pass);
      for (int i = 0; i < p.text.chunks; ++i)  // the previous pass's copies are done with them
        image_barrier(targets_[static_cast<std::size_t>(i)].image, VK_IMAGE_LAYOUT_UNDEFINED,
                      VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, 0, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                      VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT);
      VkRenderPassBeginInfo rbi{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
      rbi.renderPass = p.pass;
      rbi.framebuffer = p.framebuffer;
      rbi.renderArea = {{0, 0}, {W, H}};
      vk_.vkCmdBeginRenderPass(cmd_, &rbi, VK_SUBPASS_CONTENTS_INLINE);
      vk_.vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, p.pipeline);
      vk_.vkCmdBindDescriptorSets(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_for_kernel(), 0, 1, &set, 0, nullptr);
      const VkDeviceSize zero = 0;
      vk_.vkCmdBindVertexBuffers(cmd_, 0, 1, &vertices_.buffer, &zero);
      // Points: the whole grid (each point is placed on its pixel); the triangle: these rows.
      const std::uint32_t vh = points ? H : rows;
      const VkViewport vp{0.f, 0.f, static_cast<float>(W), static_cast<float>(vh), 0.f, 1.f};
      const VkRect2D sc{{0, 0}, {W, vh}};
      vk_.vkCmdSetViewport(cmd_, 0, 1, &vp);
      vk_.vkCmdSetScissor(cmd_, 0, 1, &sc);
      vk_.vkCmdDraw(cmd_, points ? static_cast<std::uint32_t>(n) : 3, 1, 0, 0);
      vk_.vkCmdEndRenderPass(cmd_);
      VkMemoryBarrier mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT};
      vk_.vkCmdPipelineBarrier(cmd_, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &mb, 0,
                               nullptr, 0, nullptr);
      for (int i = 0; i < p.text.chunks; ++i) {
        VkBufferImageCopy down{};  // chunk c of the results at c * W * H texels
        down.bufferOffset = VkDeviceSize{16} * W * H * static_cast<VkDeviceSize>(p.text.first_chunk + i);
        down.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        down.imageExtent = {W, rows, 1};
        vk_.vkCmdCopyImageToBuffer(cmd_, targets_[static_cast<std::size_t>(i)].image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   results.buffer, 1, &down);
      }
    }
    VkMemoryBarrier hb{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_HOST_READ_BIT};
    vk_.vkCmdPipelineBarrier(cmd_, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &hb, 0, nullptr, 0, nullptr);
    check(vk_.vkEndCommandBuffer(cmd_), "vkEndCommandBuffer");
    lap(timings_.upload);
    submit("the " + std::string(stage_name(stage_)) + " kernel of " + fn.sig.display());
    lap(timings_.execute);
    for (std::size_t chunk = 0; chunk < z.out_chunks; ++chunk)
      staging::unpack_chunk(results.floats() + chunk * z.per_draw * 4, chunk, base, n, z.out_floats, out);
    lap(timings_.readback);
  }
  return out;
}

std::unique_ptr<Session> VulkanEngine::open(pp::Target t, Stage s, std::string& why) {
  if (t != pp::Target::vk450) {
    why = "Vulkan runs SPIR-V: the vk450 target only";
    return nullptr;
  }
  if (lost) throw EngineError("vulkan: the device was abandoned after a submission that never finished");
  return std::make_unique<VulkanSession>(*this, s);
}

}  // namespace

std::unique_ptr<Engine> open_vulkan_engine(const Config& c, const EngineOptions& o) {
  return std::make_unique<VulkanEngine>(c, o);
}

}  // namespace shadebook::harness
